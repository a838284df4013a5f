#pragma once
// The QoS a foreign participant must offer and may ask for, per topic (issue 25): deploy/topics.textproto's topics
// with the QoS of their writer and reader profiles in deploy/qos/magfloor_qos.xml, as Fast DDS reads them. One
// source: the services make their readers and writers from the same profiles (common/dds/reader.hpp), and
// interop_test checks the readers a running floor announces against this table. docs/interop/QOS.md is its
// Markdown (magfloor-qos-table --out docs/interop/QOS.md; topic_table_test checks it is current).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/config/topic_table.pb.h"
#include "common/diagnostics/qos_match.hpp"

namespace mf::introspection {

struct QosTableRow {
  std::string topic, type, key, rate;
  bool stream = false;
  double counted_deadline_s = 0;  // the stream's deadline, counted by its consumers, not a DDS QoS; 0: none
  diagnostics::EndpointQos writer, reader;  // the floor's writers offer, its readers request
  int writer_history_depth = 0, reader_history_depth = 0;  // KEEP_LAST depth; 0: KEEP_ALL
};

// The rows of `table`, its QoS from the profiles Fast DDS has loaded (mf::dds::load_qos_profiles). Throws
// std::runtime_error naming a topic whose profile is not in them.
std::vector<QosTableRow> qos_table(const config::TopicTable& table);

std::string qos_table_markdown(const std::vector<QosTableRow>& rows);
nlohmann::json qos_table_json(const std::vector<QosTableRow>& rows);
// An endpoint's QoS as qos_table_json writes it: what the spy's `readers --json` gives for each reader too.
nlohmann::json endpoint_qos_json(const diagnostics::EndpointQos& qos);

}  // namespace mf::introspection
