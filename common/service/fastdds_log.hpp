#pragma once

namespace mf::service {
// Sends Fast DDS's own log (warnings and errors) through spdlog instead of its coloured stdout consumer.
void route_fastdds_log_to_spdlog();
}  // namespace mf::service
