#include "common/introspection/spy.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <sstream>

#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastrtps/types/DynamicType.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "common/config/loader.hpp"
#include "common/dds/clock.hpp"
#include "common/dds/topics.hpp"
#include "common/diagnostics/sample_format.hpp"
#include "common/introspection/qos_table.hpp"

namespace mf::introspection {
namespace fdds = eprosima::fastdds::dds;
using diagnostics::Fields;
using diagnostics::SampleMeta;
using nlohmann::json;

namespace {

std::string rate_text(double hz) { return hz <= 0 ? "-" : fmt::format("{:.1f}", hz); }

std::string age_text(double age_s) { return age_s < 0 ? "never" : fmt::format("{:.0f} ms", age_s * 1e3); }

std::string local_time(int64_t ns) {
  const time_t s = static_cast<time_t>(ns / 1'000'000'000);
  tm t{};
  localtime_r(&s, &t);
  return fmt::format("{:02}:{:02}:{:02}.{:06}", t.tm_hour, t.tm_min, t.tm_sec, (ns % 1'000'000'000) / 1000);
}

}  // namespace

Spy::Spy(const SpyOptions& options) : observer_(options) { watch_events(); }

Spy::~Spy() = default;

const diagnostics::InstallationTopics* Spy::installation_topics() const {
  std::string name;
  {
    std::lock_guard lock(events_mutex_);
    name = installation_name_;
  }
  if (name.empty()) return nullptr;
  if (name != topics_for_) {
    topics_for_ = name;
    installation_topics_.reset();
    try {
      installation_topics_ = diagnostics::installation_topics(mf::config::load_installation_file(
          mf::config::find_installation(name, mf::config::default_config_dirs()).string()));
    } catch (const std::exception&) {
      // Not on this host: the table's own expectations stand.
    }
  }
  return installation_topics_ ? &*installation_topics_ : nullptr;
}

void Spy::watch_events() {
  if (TopicTap* info = observer_.tap(std::string(dds::kInstallationTopic.name))) {
    info->add_consumer([this](const SampleMeta&, const Fields& f) {
      if (const auto* name = diagnostics::find_field(f, "name")) {
        std::lock_guard lock(events_mutex_);
        installation_name_ = diagnostics::value_text(name->value);
      }
    });
  }
  // The services report their own readers' and writers' deadline misses, liveliness changes and lost samples on
  // mf/events (common/dds/listeners.hpp), each with its running total. Read like any topic, by its type.
  TopicTap* tap = observer_.tap(std::string(dds::kEventsTopic.name));
  if (!tap) throw SpyError("cannot read mf/events: its type mf::msg::Event is neither discovered nor compiled in");
  tap->add_consumer([this](const SampleMeta&, const Fields& f) {
    const auto* topic = diagnostics::find_field(f, "topic");
    const auto* source = diagnostics::find_field(f, "source");
    const auto* kind = diagnostics::find_field(f, "kind");
    const auto* count = diagnostics::find_field(f, "count");
    if (!topic || !source || !kind || !count) return;
    const auto n = static_cast<uint64_t>(diagnostics::value_number(count->value));
    const std::string k = diagnostics::value_text(kind->value);
    std::lock_guard lock(events_mutex_);
    EventCounts& c = events_by_topic_[diagnostics::value_text(topic->value)][diagnostics::value_text(source->value)];
    if (k == "EVENT_DEADLINE_MISSED") c.deadline_missed = std::max(c.deadline_missed, n);
    else if (k == "EVENT_LIVELINESS_LOST") c.liveliness = std::max(c.liveliness, n);
    else if (k == "EVENT_SAMPLE_LOST") c.lost = std::max(c.lost, n);
  });
}

void Spy::tap_topics() { observer_.tap_topics(topic_filter_); }

std::vector<TopicRow> Spy::topic_rows() const {
  std::vector<TopicRow> rows;
  const int64_t now = dds::wall_ns();
  for (const TopicSummary& t : graph().topics()) {
    if (!topic_filter_.matches(t.name)) continue;
    TopicRow row{t, false, "unknown", {}};
    if (TopicTap* tap = observer_.find_tap(t.name)) {
      row.tapped = true;
      row.type_source = type_source_name(tap->type().source);
      row.stream = tap->stats(now);
    } else if (auto type = graph().type(t.type_name)) {
      row.type_source = type_source_name(type->source);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

namespace {

// Whether each participant's endpoints announced their types ("announced", "not announced", "some": both kinds),
// by GUID prefix; a participant with no endpoint is not in it ("-"). A foreign vendor's participant that leaves
// TypeInformation out shows "not announced".
std::map<std::string, std::string> type_information_by_participant(const DomainGraph& graph) {
  std::map<std::string, std::pair<int, int>> counts;  // with, without
  for (const auto& all : {graph.writers(), graph.readers()})
    for (const auto& e : all) {
      auto& [with, without] = counts[e.participant_guid_prefix];
      (e.has_type_object ? with : without) += 1;
    }
  std::map<std::string, std::string> out;
  for (const auto& [prefix, c] : counts)
    out[prefix] = c.second == 0 ? "announced" : c.first == 0 ? "not announced" : "some";
  return out;
}

}  // namespace

std::string Spy::participants_text(bool as_json) const {
  const auto all = graph().participants();
  const auto announced = type_information_by_participant(graph());
  auto type_information_text = [&](const std::string& prefix) {
    const auto it = announced.find(prefix);
    return it == announced.end() ? std::string("-") : it->second;
  };
  if (as_json) {
    json out = json::array();
    for (const auto& p : all)
      out.push_back({{"name", p.name}, {"guid", p.guid_prefix}, {"vendor", p.vendor}, {"host", p.host},
                     {"process", p.process}, {"user", p.user}, {"address", p.address},
                     {"type_information", type_information_text(p.guid_prefix)}});
    return out.dump(2) + "\n";
  }
  std::string text = fmt::format("{:<24} {:<38} {:<20} {:<13} {:<16} {:>8}  {}\n", "NAME", "GUID PREFIX", "VENDOR",
                                 "TYPE INFO", "HOST", "PROCESS", "ADDRESS");
  for (const auto& p : all)
    text += fmt::format("{:<24} {:<38} {:<20} {:<13} {:<16} {:>8}  {}\n", p.name.empty() ? "(unnamed)" : p.name,
                        p.guid_prefix, p.vendor, type_information_text(p.guid_prefix), p.host, p.process,
                        p.address);
  return text + fmt::format("{} participant(s)\n", all.size());
}

std::string Spy::mismatches_text(bool as_json) const {
  auto all = graph().mismatches();
  std::erase_if(all, [&](const Mismatch& m) { return !topic_filter_.matches(m.writer.topic); });
  auto who = [&](const EndpointEntry& e) {
    auto p = graph().participant(e.participant_guid_prefix);
    if (!p) return e.participant_guid_prefix;
    return (p->name.empty() ? e.participant_guid_prefix : p->name) + " (" + p->vendor + ")";
  };
  if (as_json) {
    json out = json::array();
    for (const auto& m : all)
      out.push_back({{"topic", m.writer.topic}, {"writer", who(m.writer)}, {"writer_guid", m.writer.guid},
                     {"reader", who(m.reader)}, {"reader_guid", m.reader.guid}, {"reasons", m.reasons}});
    return out.dump(2) + "\n";
  }
  std::string text;
  for (const auto& m : all) {
    text += fmt::format("{}: writer {} does not match reader {}\n", m.writer.topic, who(m.writer), who(m.reader));
    for (const auto& reason : m.reasons) text += "  incompatible QoS, " + reason + "\n";
  }
  return text + fmt::format("{} incompatible writer-reader pair(s)\n", all.size());
}

std::string Spy::endpoints_text(bool writers, bool as_json) const {
  auto all = writers ? graph().writers() : graph().readers();
  std::erase_if(all, [&](const EndpointEntry& e) { return !topic_filter_.matches(e.topic); });
  auto participant_name = [&](const EndpointEntry& e) {
    auto p = graph().participant(e.participant_guid_prefix);
    return p && !p->name.empty() ? p->name : e.participant_guid_prefix;
  };
  if (as_json) {
    json out = json::array();
    for (const auto& e : all) {
      json entry{{"guid", e.guid}, {"participant", participant_name(e)}, {"topic", e.topic}, {"type", e.type_name}};
      entry.update(endpoint_qos_json(e.qos));
      out.push_back(std::move(entry));
    }
    return out.dump(2) + "\n";
  }
  std::string text = fmt::format("{:<24} {:<24} {:<28} {:<12} {:<16} {}\n", "TOPIC", "PARTICIPANT", "TYPE",
                                 "RELIABILITY", "DURABILITY", "DEADLINE");
  for (const auto& e : all)
    text += fmt::format("{:<24} {:<24} {:<28} {:<12} {:<16} {}\n", e.topic, participant_name(e), e.type_name,
                        e.qos.reliable ? "reliable" : "best effort",
                        e.qos.transient_local ? "transient local" : "volatile",
                        e.qos.deadline_s > 0 ? fmt::format("{:g} ms", e.qos.deadline_s * 1e3) : "-");
  return text + fmt::format("{} {}(s)\n", all.size(), writers ? "writer" : "reader");
}

std::string Spy::topics_text(bool verbose, bool as_json) const {
  const auto rows = topic_rows();
  if (as_json) {
    json out = json::array();
    for (const auto& r : rows) {
      json t{{"name", r.summary.name}, {"type", r.summary.type_name}, {"writers", r.summary.writers},
             {"readers", r.summary.readers}, {"type_discovered", r.summary.type_discovered},
             {"type_source", r.type_source}};
      if (verbose) t["rate_hz"] = r.stream.rate_hz, t["instances"] = r.stream.instances,
                   t["received"] = r.stream.received, t["lost"] = r.stream.lost;
      out.push_back(t);
    }
    return out.dump(2) + "\n";
  }
  std::string text;
  if (!verbose) {
    text = fmt::format("{:<26} {:<32} {:>7} {:>7}\n", "TOPIC", "TYPE", "WRITERS", "READERS");
    for (const auto& r : rows)
      text += fmt::format("{:<26} {:<32} {:>7} {:>7}\n", r.summary.name, r.summary.type_name, r.summary.writers,
                          r.summary.readers);
  } else {
    text = fmt::format("{:<26} {:<30} {:>3} {:>3} {:>9} {:>5} {:>6}  {}\n", "TOPIC", "TYPE", "W", "R", "RATE Hz",
                       "INST", "SPY LOST", "TYPE FROM");
    for (const auto& r : rows)
      text += fmt::format("{:<26} {:<30} {:>3} {:>3} {:>9} {:>5} {:>6}  {}\n", r.summary.name, r.summary.type_name,
                          r.summary.writers, r.summary.readers, r.tapped ? rate_text(r.stream.rate_hz) : "?",
                          r.tapped ? std::to_string(r.stream.instances) : "?",
                          r.tapped ? std::to_string(r.stream.lost) : "?",
                          r.type_source);
  }
  return text + fmt::format("{} topic(s)\n", rows.size());
}

size_t Spy::show(const std::string& topic, size_t count, bool as_json, const std::function<bool()>& keep_going,
                 std::ostream& out) {
  tap_topics();
  struct Printed {
    std::string topic;
    std::string text;
  };
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<Printed> queue;
  std::vector<std::pair<TopicTap*, int>> consumers;
  std::string filter_error;
  observer_.for_each_tap([&](const std::string& name, TopicTap& tap) {
      if (topic != "all" && name != topic) return;
      if (topic == "all" && (!topic_filter_.matches(name) || name == dds::kEventsTopic.name)) return;
      TopicTap* t = &tap;
      const std::string header_type = fmt::format("{}, {} type", t->type().type->get_name(),
                                                  type_source_name(t->type().source));
      const int id = t->add_consumer([&, t, header_type](const SampleMeta& meta, const Fields& fields) {
        if (!content_filter_.empty()) {
          if (auto unknown = content_filter_.unknown_fields(fields); !unknown.empty()) {
            std::lock_guard l(mutex);
            filter_error = fmt::format("filter '{}': {} has no field '{}'", content_filter_.expression(),
                                       t->topic(), unknown.front());
            cv.notify_all();
            return;
          }
          if (!content_filter_.matches(fields)) return;
        }
        std::string text;
        if (as_json) {
          text = json{{"topic", t->topic()}, {"type", t->type().type->get_name()},
                      {"type_source", type_source_name(t->type().source)}, {"writer", meta.writer},
                      {"sequence", meta.sequence}, {"source_timestamp_ns", meta.source_ns},
                      {"reception_timestamp_ns", meta.reception_ns}, {"data", diagnostics::json_object(fields)}}
                     .dump() + "\n";
        } else {
          text = fmt::format("--- {} ({}) seq {} from {} at {}\n", t->topic(), header_type, meta.sequence, meta.writer,
                             local_time(meta.source_ns)) +
                 diagnostics::yaml_text(fields);
        }
        std::lock_guard l(mutex);
        if (queue.size() < 10000) queue.push_back({t->topic(), std::move(text)});
        cv.notify_all();
      });
      consumers.emplace_back(t, id);
  });
  if (consumers.empty()) {
    const auto known = graph().topics();
    const bool exists = std::any_of(known.begin(), known.end(), [&](const TopicSummary& s) { return s.name == topic; });
    throw SpyError(topic == "all" ? "no topic with a writer and a known type is selected"
                   : exists       ? "topic " + topic + " has no writer whose type is known yet"
                                  : "no topic " + topic + " on this domain (see 'topics')");
  }
  size_t printed = 0;
  while ((count == 0 || printed < count) && keep_going()) {
    std::unique_lock lock(mutex);
    cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return !queue.empty() || !filter_error.empty(); });
    if (!filter_error.empty()) break;
    while (!queue.empty() && (count == 0 || printed < count)) {
      out << queue.front().text;
      queue.pop_front();
      ++printed;
    }
    out.flush();
  }
  for (auto& [tap, id] : consumers) tap->remove_consumer(id);
  if (!filter_error.empty()) throw SpyError(filter_error);
  return printed;
}

std::vector<HealthRow> Spy::health_rows() const {
  std::vector<HealthRow> rows;
  const int64_t now = dds::wall_ns();
  const diagnostics::InstallationTopics* here = installation_topics();
  for (const auto& t : observer_.table().topic()) {
    if (!topic_filter_.matches(t.name())) continue;
    // A sensor this installation does not have: none of the topic's writers runs here.
    if (here && std::all_of(t.writers().begin(), t.writers().end(),
                            [&](const std::string& w) { return here->absent_writers.count(w) > 0; }))
      continue;
    HealthRow row;
    row.expected.topic = t.name();
    row.expected.writer = fmt::format("{}", fmt::join(t.writers(), ", "));
    row.expected.rate_hz = diagnostics::expected_rate_hz(t.rate());
    if (here)
      if (const auto rate = here->rate_hz.find(t.name()); rate != here->rate_hz.end()) row.expected.rate_hz = rate->second;
    row.expected.deadline_s = observer_.table_deadline_s(t.name());
    row.observed.writers = static_cast<int>(graph().writers_of(t.name()).size());
    if (TopicTap* tap = observer_.find_tap(t.name())) {
      row.observed.stream = tap->stats(now);
      const auto h = tap->health();
      row.observed.deadline_missed = h.deadline_missed;
      row.observed.liveliness_changes = h.liveliness_lost + h.liveliness_regained;
      row.observed.stream.lost += h.samples_lost;
    }
    {
      std::lock_guard events_lock(events_mutex_);
      if (auto it = events_by_topic_.find(t.name()); it != events_by_topic_.end()) {
        for (const auto& [source, c] : it->second) {
          row.observed.deadline_missed += c.deadline_missed;
          row.observed.liveliness_changes += c.liveliness;
          row.observed.reported_lost += c.lost;
          if (c.deadline_missed) row.deadline_missed_by_source[source] = c.deadline_missed;
        }
      }
    }
    row.verdict = diagnostics::judge_topic(row.expected, row.observed);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string Spy::health_text(bool as_json) const {
  const auto rows = health_rows();
  if (as_json) {
    json out = json::array();
    for (const auto& r : rows)
      out.push_back({{"topic", r.expected.topic}, {"state", diagnostics::topic_state_name(r.verdict.state)},
                     {"reason", r.verdict.reason}, {"expected_rate_hz", r.expected.rate_hz},
                     {"rate_hz", r.observed.stream.rate_hz}, {"instances", r.observed.stream.instances},
                     {"writers", r.observed.writers}, {"deadline_s", r.expected.deadline_s},
                     {"deadline_missed", r.observed.deadline_missed},
                     {"deadline_missed_by_source", r.deadline_missed_by_source},
                     {"lost_by_spy", r.observed.stream.lost}, {"lost_by_readers", r.observed.reported_lost},
                     {"liveliness_changes", r.observed.liveliness_changes},
                     {"age_s", r.observed.stream.age_s}});
    return out.dump(2) + "\n";
  }
  // LOST: what the spy's own reader missed (a normal-priority tool on a busy host), then what the installation's
  // readers reported lost on mf/events: only the second is the stack's.
  std::string text = fmt::format("{:<24} {:<13} {:>16} {:>3} {:>8} {:>13} {:>5} {:>9}  {}\n", "TOPIC", "STATE",
                                 "RATE Hz (EXP)", "W", "DL MISS", "LOST SPY/RDRS", "LIVE", "AGE", "WHY");
  size_t flagged = 0;
  for (const auto& r : rows) {
    flagged += r.verdict.flagged();
    const auto& s = r.observed.stream;
    const double per_instance = s.rate_hz / static_cast<double>(std::max<size_t>(s.instances, 1));
    std::string why = r.verdict.reason;
    for (const auto& [source, n] : r.deadline_missed_by_source)
      why += fmt::format("{}{} missed {}", why.empty() ? "" : "; ", source, n);
    text += fmt::format("{:<24} {}{:<12} {:>16} {:>3} {:>8} {:>13} {:>5} {:>9}  {}\n", r.expected.topic,
                        r.verdict.flagged() ? "!" : " ", diagnostics::topic_state_name(r.verdict.state),
                        fmt::format("{} ({})", rate_text(per_instance),
                                    r.expected.rate_hz > 0 ? fmt::format("{:g}", r.expected.rate_hz) : "-"),
                        r.observed.writers, r.observed.deadline_missed, fmt::format("{}/{}", s.lost, r.observed.reported_lost),
                        r.observed.liveliness_changes, age_text(s.age_s), why);
  }
  return text + fmt::format("{} topic(s), {} flagged\n", rows.size(), flagged);
}

}  // namespace mf::introspection
