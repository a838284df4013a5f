#include "common/introspection/qos_table.hpp"

#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/attributes/SubscriberAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include "common/introspection/endpoint_qos.hpp"

namespace mf::introspection {
namespace {

namespace xml = eprosima::fastrtps::xmlparser;

int history_depth(const eprosima::fastdds::dds::HistoryQosPolicy& history) {
  return history.kind == eprosima::fastdds::dds::KEEP_LAST_HISTORY_QOS ? history.depth : 0;
}

std::string history_text(int depth) { return depth > 0 ? fmt::format("keep last {}", depth) : "keep all"; }

std::string liveliness_text(const diagnostics::EndpointQos& q) {
  return q.liveliness_lease_s > 0
             ? fmt::format("{}, lease {}", diagnostics::liveliness_name(q.liveliness), diagnostics::period_text(q.liveliness_lease_s))
             : diagnostics::liveliness_name(q.liveliness);
}

// One row of a Markdown table: the policies of one side.
std::string side_row(const QosTableRow& r, const diagnostics::EndpointQos& q, int depth) {
  return fmt::format("| `{}` | `{}` | {} | {} | {} | {} | {} | {} | {} |\n", r.topic, r.type,
                     q.reliable ? "reliable" : "best effort", q.transient_local ? "transient local" : "volatile",
                     q.deadline_s > 0 ? diagnostics::period_text(q.deadline_s) : "none", liveliness_text(q),
                     q.exclusive_ownership ? "exclusive" : "shared",
                     q.partitions.empty() ? "default" : fmt::format("{}", fmt::join(q.partitions, ", ")),
                     history_text(depth));
}

constexpr const char* kHeader =
    "| Topic | Type | Reliability | Durability | Deadline | Liveliness | Ownership | Partition | History |\n"
    "|---|---|---|---|---|---|---|---|---|\n";

}  // namespace

std::vector<QosTableRow> qos_table(const config::TopicTable& table) {
  std::vector<QosTableRow> rows;
  for (const auto& t : table.topic()) {
    eprosima::fastrtps::PublisherAttributes writer;
    eprosima::fastrtps::SubscriberAttributes reader;
    if (xml::XMLProfileManager::fillPublisherAttributes(t.writer_profile(), writer, false) != xml::XMLP_ret::XML_OK)
      throw std::runtime_error(t.name() + ": writer profile '" + t.writer_profile() + "' is not in the QoS file");
    if (xml::XMLProfileManager::fillSubscriberAttributes(t.reader_profile(), reader, false) != xml::XMLP_ret::XML_OK)
      throw std::runtime_error(t.name() + ": reader profile '" + t.reader_profile() + "' is not in the QoS file");
    QosTableRow r;
    r.topic = t.name();
    r.type = t.type();
    r.key = t.key();
    r.rate = t.rate();
    r.stream = t.stream();
    r.counted_deadline_s = t.deadline_s();
    r.writer = endpoint_qos(writer.qos);
    r.reader = endpoint_qos(reader.qos);
    r.writer_history_depth = history_depth(writer.topic.historyQos);
    r.reader_history_depth = history_depth(reader.topic.historyQos);
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string qos_table_markdown(const std::vector<QosTableRow>& rows) {
  std::string md =
      "# The QoS of the floor's topics, for a participant of another vendor\n\n"
      "Generated from `deploy/topics.textproto` and `deploy/qos/magfloor_qos.xml` by `build/bin/magfloor-qos-table "
      "--out docs/interop/QOS.md`; `topic_table_test` fails when it is not current, and `interop_test` checks every "
      "reader a running floor announces against it. Join with the `magfloor_interop` participant profile on the "
      "floor's side (`deploy/README.md`, \"Another vendor's DDS\").\n\n"
      "## What a foreign writer must offer\n\n"
      "The floor's readers request these. A writer matches when it offers at least as much: reliable where "
      "reliable is asked, transient local where it is asked, a deadline no longer, liveliness as strong with a "
      "lease no longer, the same ownership kind and a partition in common (DDS 1.4 §2.2.3). `magfloor-spy "
      "mismatches` says which policy a writer that did not match failed.\n\n";
  md += kHeader;
  for (const auto& r : rows) md += side_row(r, r.reader, r.reader_history_depth);
  md += "\n## What a foreign reader may ask for\n\n"
        "The floor's writers offer these; a reader matches when it asks for no more.\n\n";
  md += kHeader;
  for (const auto& r : rows) md += side_row(r, r.writer, r.writer_history_depth);
  md += "\n## Keys, rates and the deadlines the floor counts itself\n\n"
        "A 1 kHz stream carries no DDS deadline (Fast DDS 2.9 re-arms a timer for every sample): its consumers "
        "count it in their own loop time, and a foreign writer of it is held to that count the same way (for "
        "`mf/coil_targets`, a missed deadline drives the section to 0 A).\n\n"
        "| Topic | Key | Rate | Stream | Counted deadline |\n|---|---|---|---|---|\n";
  for (const auto& r : rows)
    md += fmt::format("| `{}` | {} | {} | {} | {} |\n", r.topic, r.key.empty() ? "none" : "`" + r.key + "`", r.rate,
                      r.stream ? "yes" : "no",
                      r.counted_deadline_s > 0 ? diagnostics::period_text(r.counted_deadline_s) : "none");
  return md;
}

nlohmann::json endpoint_qos_json(const diagnostics::EndpointQos& q) {
  return {{"reliable", q.reliable},
          {"transient_local", q.transient_local},
          {"deadline_s", q.deadline_s},
          {"exclusive_ownership", q.exclusive_ownership},
          {"liveliness", diagnostics::liveliness_name(q.liveliness)},
          {"liveliness_lease_s", q.liveliness_lease_s},
          {"partitions", q.partitions}};
}

nlohmann::json qos_table_json(const std::vector<QosTableRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& r : rows)
    out.push_back({{"topic", r.topic},
                   {"type", r.type},
                   {"key", r.key},
                   {"rate", r.rate},
                   {"stream", r.stream},
                   {"counted_deadline_s", r.counted_deadline_s},
                   {"writer", endpoint_qos_json(r.writer)},
                   {"reader", endpoint_qos_json(r.reader)},
                   {"writer_history_depth", r.writer_history_depth},
                   {"reader_history_depth", r.reader_history_depth}});
  return out;
}

}  // namespace mf::introspection
