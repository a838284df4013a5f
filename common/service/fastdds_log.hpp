#pragma once

namespace mf::service {
// Sends Fast DDS's own log through spdlog instead of its coloured stdout consumer: warnings and errors for
// services, errors only for command-line tools (whose output is for people and scripts).
void route_fastdds_log_to_spdlog(bool warnings = true);
}  // namespace mf::service
