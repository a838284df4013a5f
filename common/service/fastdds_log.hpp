#pragma once
#include "common/dds/event_sink.hpp"

namespace mf::service {
// Sends Fast DDS's own log through spdlog instead of its coloured stdout consumer: warnings and errors for
// services, errors only for command-line tools (whose output is for people and scripts).
void route_fastdds_log_to_spdlog(bool warnings = true);
// Fast DDS's warnings off from now on (its errors still said): a thread that logs one per spin would flood the log.
void quiet_fastdds_warnings();
// Fast DDS's DDS Security errors (a peer's permissions refused, a remote writer its grant does not allow) go to these
// events as well as to the log, ten in ten seconds at most; null: the log alone. Not owned: unset before it goes.
void report_security_errors_to(mf::dds::EventSink* events);
}  // namespace mf::service
