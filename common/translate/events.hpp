#pragma once
// mf::msg::Event <-> mf::dds::EventRecord: the one place the events IDL meets the domain type.
#include <string>

#include "common/dds/event_sink.hpp"
#include "system.h"

namespace mf::translate {

// `source` is the service instance raising it; `published_ns` the write time.
mf::msg::Event to_msg(const mf::dds::EventRecord& record, const std::string& source, int64_t published_ns);
mf::dds::EventRecord from_msg(const mf::msg::Event& msg);

const char* severity_name(mf::dds::EventSeverity severity);
const char* kind_name(mf::dds::EventKind kind);

}  // namespace mf::translate
