#include "common/translate/events.hpp"

#include "common/translate/text.hpp"

namespace mf::translate {

namespace {
mf::msg::Severity to_msg(mf::dds::EventSeverity s) {
  switch (s) {
    case mf::dds::EventSeverity::kInfo: return mf::msg::SEVERITY_INFO;
    case mf::dds::EventSeverity::kWarning: return mf::msg::SEVERITY_WARNING;
    case mf::dds::EventSeverity::kError: return mf::msg::SEVERITY_ERROR;
    case mf::dds::EventSeverity::kShutoff: return mf::msg::SEVERITY_SHUTOFF;
  }
  return mf::msg::SEVERITY_ERROR;
}

mf::dds::EventSeverity from_msg(mf::msg::Severity s) {
  switch (s) {
    case mf::msg::SEVERITY_INFO: return mf::dds::EventSeverity::kInfo;
    case mf::msg::SEVERITY_WARNING: return mf::dds::EventSeverity::kWarning;
    case mf::msg::SEVERITY_ERROR: return mf::dds::EventSeverity::kError;
    case mf::msg::SEVERITY_SHUTOFF: return mf::dds::EventSeverity::kShutoff;
  }
  return mf::dds::EventSeverity::kError;
}

struct KindPair {
  mf::dds::EventKind domain;
  mf::msg::EventKind wire;
  const char* name;
};
constexpr KindPair kKinds[] = {
    {mf::dds::EventKind::kGeneric, mf::msg::EVENT_GENERIC, "generic"},
    {mf::dds::EventKind::kDeadlineMissed, mf::msg::EVENT_DEADLINE_MISSED, "deadline-missed"},
    {mf::dds::EventKind::kLivelinessLost, mf::msg::EVENT_LIVELINESS_LOST, "liveliness-lost"},
    {mf::dds::EventKind::kSampleLost, mf::msg::EVENT_SAMPLE_LOST, "sample-lost"},
    {mf::dds::EventKind::kShutoff, mf::msg::EVENT_SHUTOFF, "shutoff"},
    {mf::dds::EventKind::kFailsafe, mf::msg::EVENT_FAILSAFE, "failsafe"},
    {mf::dds::EventKind::kFault, mf::msg::EVENT_FAULT, "fault"},
    {mf::dds::EventKind::kModeChange, mf::msg::EVENT_MODE_CHANGE, "mode-change"},
    {mf::dds::EventKind::kCommandRefused, mf::msg::EVENT_COMMAND_REFUSED, "command-refused"},
    {mf::dds::EventKind::kConfigError, mf::msg::EVENT_CONFIG_ERROR, "config-error"},
    {mf::dds::EventKind::kSecurity, mf::msg::EVENT_SECURITY, "security"},
};
}  // namespace

mf::msg::Event to_msg(const mf::dds::EventRecord& record, const std::string& source, int64_t published_ns) {
  mf::msg::Event msg;
  msg.stamp().measured_ns(record.measured_ns ? record.measured_ns : published_ns);
  msg.stamp().published_ns(published_ns);
  msg.source(bounded(source, 48));
  msg.severity(to_msg(record.severity));
  msg.kind(mf::msg::EVENT_GENERIC);
  for (const auto& k : kKinds)
    if (k.domain == record.kind) msg.kind(k.wire);
  msg.mover_id(static_cast<int16_t>(record.mover_id));
  msg.section_id(static_cast<int16_t>(record.section_id));
  msg.topic(bounded(record.topic, 64));
  msg.count(static_cast<uint32_t>(record.count));
  msg.text(bounded(record.text, 256));
  return msg;
}

mf::dds::EventRecord from_msg(const mf::msg::Event& msg) {
  mf::dds::EventRecord r;
  r.severity = from_msg(msg.severity());
  for (const auto& k : kKinds)
    if (k.wire == msg.kind()) r.kind = k.domain;
  r.mover_id = msg.mover_id();
  r.section_id = msg.section_id();
  r.topic = msg.topic();
  r.count = msg.count();
  r.text = msg.text();
  r.measured_ns = msg.stamp().measured_ns();
  return r;
}

const char* severity_name(mf::dds::EventSeverity severity) {
  switch (severity) {
    case mf::dds::EventSeverity::kInfo: return "info";
    case mf::dds::EventSeverity::kWarning: return "warning";
    case mf::dds::EventSeverity::kError: return "error";
    case mf::dds::EventSeverity::kShutoff: return "shutoff";
  }
  return "?";
}

const char* kind_name(mf::dds::EventKind kind) {
  for (const auto& k : kKinds)
    if (k.domain == kind) return k.name;
  return "?";
}

}  // namespace mf::translate
