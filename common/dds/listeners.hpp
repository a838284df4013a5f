#pragma once
// Listeners that turn DDS status callbacks into counters and events. No control work runs here: a listener
// only counts and posts; the service's own threads read the samples.
#include <atomic>
#include <functional>
#include <mutex>
#include <string>

#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include "common/dds/event_sink.hpp"
#include "common/dds/filter_gate.hpp"
#include "common/dds/health.hpp"

namespace mf::dds {

// A stopped stream misses its deadline every period: the first miss is reported at once, then at most one event
// a second carries the running count (the counters themselves are always exact). Lost samples likewise.
inline constexpr int64_t kRepeatReportIntervalNs = 1'000'000'000;

class RepeatLimiter {
 public:
  // True for the first call and then at most once per kRepeatReportIntervalNs.
  bool allow(int64_t now_ns) {
    if (now_ns - last_ns_ < kRepeatReportIntervalNs) return false;
    last_ns_ = now_ns;
    return true;
  }

 private:
  int64_t last_ns_ = 0;
};

// A count of something dropped (a malformed datagram, by reason) and the throttle for logging it.
struct DropCount {
  uint64_t count = 0;
  RepeatLimiter limiter;
  // Counts one; true if it may be logged now.
  bool add(int64_t now_ns) {
    ++count;
    return limiter.allow(now_ns);
  }
};

class WriterHealthListener : public eprosima::fastdds::dds::DataWriterListener {
 public:
  WriterHealthListener(std::string topic, EventSink* events) : topic_(std::move(topic)), events_(events) {}
  // Opened at every match change: a remote reader's filter is in place or gone by then (filter_gate.hpp).
  void set_filter_gate(FilterGate* gate) { gate_ = gate; }
  EntityHealth& health() { return health_; }
  const EntityHealth& health() const { return health_; }

  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& status) override;
  void on_offered_deadline_missed(eprosima::fastdds::dds::DataWriter*,
                                  const eprosima::fastdds::dds::OfferedDeadlineMissedStatus& status) override;
  void on_offered_incompatible_qos(eprosima::fastdds::dds::DataWriter*,
                                   const eprosima::fastdds::dds::OfferedIncompatibleQosStatus& status) override;
  void on_liveliness_lost(eprosima::fastdds::dds::DataWriter*,
                          const eprosima::fastdds::dds::LivelinessLostStatus& status) override;

 private:
  std::string topic_;
  EventSink* events_;
  FilterGate* gate_ = nullptr;
  EntityHealth health_;
  RepeatLimiter deadline_reports_;

 public:
  void set_deadline_events(bool on) { deadline_events_.store(on); }

 private:
  std::atomic<bool> deadline_events_{true};
};

class ReaderHealthListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  // `report_lost` false: a content-filtered reader, for which Fast DDS counts every filtered-out sample as lost.
  ReaderHealthListener(std::string topic, EventSink* events, bool report_lost = true)
      : topic_(std::move(topic)), events_(events), report_lost_(report_lost) {}
  EntityHealth& health() { return health_; }
  const EntityHealth& health() const { return health_; }

  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override;
  void on_requested_deadline_missed(eprosima::fastdds::dds::DataReader*,
                                    const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& status) override;
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& status) override;
  void on_sample_lost(eprosima::fastdds::dds::DataReader*, const eprosima::fastdds::dds::SampleLostStatus& status) override;
  void on_sample_rejected(eprosima::fastdds::dds::DataReader*,
                          const eprosima::fastdds::dds::SampleRejectedStatus& status) override;
  void on_requested_incompatible_qos(eprosima::fastdds::dds::DataReader*,
                                     const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& status) override;
  // The reader counted its stream deadline's misses (Reader::check_deadline): `total` so far.
  void deadline_missed(uint64_t total);
  // One caller at a time: the receive thread, or the owner handing on what came before (Reader::on_data).
  void on_data_available(eprosima::fastdds::dds::DataReader*) override {
    std::lock_guard lock(on_data_mutex_);
    if (on_data_) on_data_();
  }
  // Set before data_available is enabled on the reader (Reader::on_data), never after.
  void set_on_data(std::function<void()> on_data) { on_data_ = std::move(on_data); }

 private:
  std::function<void()> on_data_;
  std::mutex on_data_mutex_;
  std::string topic_;
  EventSink* events_;
  EntityHealth health_;
  bool report_lost_;
  RepeatLimiter lost_reports_;
  RepeatLimiter deadline_reports_;

 public:
  // Deadline misses are always counted; whether they become events is the owner's call (an amplifier whose
  // section is idle expects no targets).
  void set_deadline_events(bool on) { deadline_events_.store(on); }

 private:
  std::atomic<bool> deadline_events_{true};
};

}  // namespace mf::dds
