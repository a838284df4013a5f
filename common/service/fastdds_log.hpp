#pragma once

namespace mf::service {
// Sends Fast DDS's own log through spdlog instead of its coloured stdout consumer: warnings and errors for
// services, errors only for command-line tools (whose output is for people and scripts).
void route_fastdds_log_to_spdlog(bool warnings = true);
// Fast DDS's warnings off from now on (its errors still said): a thread that logs one per spin would flood the log.
void quiet_fastdds_warnings();
}  // namespace mf::service
