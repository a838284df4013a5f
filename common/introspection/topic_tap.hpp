#pragma once
// A reader of any topic by its DynamicType, on its own thread: counts every sample (rate, writers' sequence gaps,
// instances, age) and hands the flattened samples to whoever listens (the spy's show, the recorder). Samples are
// flattened only while someone listens.
#include <atomic>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastrtps/types/DynamicTypePtr.h>

#include "common/diagnostics/csv_log.hpp"
#include "common/diagnostics/fields.hpp"
#include "common/diagnostics/stream_stats.hpp"
#include "common/dds/health.hpp"
#include "common/dds/listeners.hpp"
#include "common/dds/participant.hpp"
#include "common/introspection/domain_graph.hpp"

namespace mf::introspection {

class RawPubSubType;

struct TapOptions {
  std::string reader_profile;  // from the topic table; empty: QoS chosen to match every writer (see make_tap_qos)
  int history_depth = 1000;    // keep-last depth: a second of a 1 kHz stream waits here if the consumer lags
};

// A reader QoS that matches every writer discovered so far: reliable only if all of them are, transient local
// only if all of them are (a late joiner then gets their history), keep-last `depth`, no data sharing.
eprosima::fastdds::dds::DataReaderQos make_tap_qos(dds::Participant& participant, const std::string& topic,
                                                   const std::vector<EndpointEntry>& writers,
                                                   const TapOptions& options);

class TopicTap {
 public:
  using Consumer = std::function<void(const diagnostics::SampleMeta&, const diagnostics::Fields&)>;

  // Throws dds::DdsError naming the topic if the reader cannot be made.
  // `first`: a consumer attached before the reader exists, so that it sees every sample (the recorder's).
  TopicTap(dds::Participant& participant, const std::string& topic, const TypeEntry& type,
           const eprosima::fastdds::dds::DataReaderQos& qos, Consumer first = {});
  ~TopicTap();
  TopicTap(const TopicTap&) = delete;
  TopicTap& operator=(const TopicTap&) = delete;

  int add_consumer(Consumer consumer);
  void remove_consumer(int id);

  const std::string& topic() const { return topic_; }
  const TypeEntry& type() const { return type_; }
  diagnostics::StreamSnapshot stats(int64_t now_ns) const { return stats_.snapshot(now_ns); }
  dds::HealthSnapshot health() const { return listener_.health().snapshot(); }
  uint64_t undecodable() const { return undecodable_.load(); }  // samples whose bytes did not decode by the type

 private:
  void run();

  dds::Participant& participant_;
  RawPubSubType* raw_ = nullptr;  // registered in the participant, which owns it
  std::string topic_;
  TypeEntry type_;
  dds::ReaderHealthListener listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  diagnostics::StreamStats stats_;
  std::mutex consumers_mutex_;
  std::map<int, Consumer> consumers_;
  int next_consumer_ = 1;
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> undecodable_{0};
  std::thread thread_;
};

}  // namespace mf::introspection
