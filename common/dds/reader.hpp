#pragma once
// A typed DataReader made from the topic's XML profile, optionally through a ContentFilteredTopic, with its
// health counted and reported. Samples are taken by the service's own thread (wait_for_data / take_latest), or
// handed on by on_data() on Fast DDS's receive thread, which may copy them and wake a loop and nothing more.
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "common/diagnostics/stream_deadline.hpp"
#include "common/dds/clock.hpp"
#include "common/dds/listeners.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/section_filter.hpp"
#include "common/dds/topics.hpp"

namespace mf::dds {

struct ContentFilter {
  std::string name;                     // unique per participant, e.g. "mf/coil_targets/section3"
  std::string expression;               // DDS SQL, e.g. "section_id = %0"
  std::vector<std::string> parameters;
  std::string filter_class;             // empty: DDS SQL; else a registered filter class
};

template <class PubSubT>
class Reader : public DeadlineWatched {
 public:
  using Data = typename PubSubT::type;
  using QosOverride = std::function<void(eprosima::fastdds::dds::DataReaderQos&)>;

  Reader(Participant& participant, const TopicSpec& spec, EventSink* events = nullptr,
         const ContentFilter* filter = nullptr, const QosOverride& override_qos = {})
      : participant_(participant),
        subscriber_(participant.subscriber()),
        listener_(std::make_unique<ReaderHealthListener>(std::string(spec.name), events, filter == nullptr)),
        deadline_(static_cast<int64_t>(spec.deadline_s * 1e9)) {
    namespace fdds = eprosima::fastdds::dds;
    fdds::Topic* topic = participant.topic<PubSubT>(spec.name);
    fdds::TopicDescription* description = topic;
    if (filter)
      description = participant.filtered_topic(topic, filter->name, filter->expression, filter->parameters,
                                               filter->filter_class);
    fdds::DataReaderQos qos;
    if (subscriber_->get_datareader_qos_from_profile(std::string(spec.reader_profile), qos) != ReturnCode_t::RETCODE_OK)
      throw DdsError("reader profile '" + std::string(spec.reader_profile) + "' is not in the QoS file");
    if (override_qos) override_qos(qos);
    // Data arrival is left to the wait-set; the listener sees only health statuses.
    fdds::StatusMask mask = fdds::StatusMask::requested_deadline_missed();
    mask << fdds::StatusMask::liveliness_changed() << fdds::StatusMask::sample_lost()
         << fdds::StatusMask::sample_rejected() << fdds::StatusMask::subscription_matched()
         << fdds::StatusMask::requested_incompatible_qos();
    reader_ = participant.create_reader(description, qos, listener_.get(), mask, spec.stream);
    if (!reader_) {
      const std::string why = participant.permission_refusal(spec.name, false);
      throw DdsError("could not create a reader on " + std::string(spec.name) + (why.empty() ? "" : ": " + why));
    }
    mask_ = mask;
    reader_->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
    waitset_.attach_condition(reader_->get_statuscondition());
    active_.reserve(4);  // the wait-set fills it on every wake-up: no allocation then
    if (deadline_.deadline_ns() > 0) participant_.watch_deadline(this);
  }
  ~Reader() override {
    if (deadline_.deadline_ns() > 0) participant_.unwatch_deadline(this);
    waitset_.detach_condition(reader_->get_statuscondition());
    subscriber_->delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Blocks the calling thread until data is available or the timeout passes. Allocation-free.
  bool wait_for_data(std::chrono::nanoseconds timeout) {
    const auto ns = timeout.count();
    const eprosima::fastrtps::Duration_t d(static_cast<int32_t>(ns / 1'000'000'000),
                                           static_cast<uint32_t>(ns % 1'000'000'000));
    return waitset_.wait(active_, d) == ReturnCode_t::RETCODE_OK;
  }

  // From now on `on_data` runs on Fast DDS's receive thread (the feed) whenever samples arrive, instead of the
  // wait-set waking: it takes them (take / take_latest) and hands them on. No control work there (DESIGN.md).
  void on_data(std::function<void()> on_data) {
    listener_->set_on_data(std::move(on_data));
    reader_->set_listener(listener_.get(), mask_ << eprosima::fastdds::dds::StatusMask::data_available());
    listener_->on_data_available(reader_);  // what came before (a transient-local history) is handed on too
  }

  // The next valid sample, if any. `info` gets its SampleInfo.
  bool take(Data& out, eprosima::fastdds::dds::SampleInfo* info = nullptr) {
    eprosima::fastdds::dds::SampleInfo local;
    eprosima::fastdds::dds::SampleInfo& i = info ? *info : local;
    while (reader_->take_next_sample(&out, &i) == ReturnCode_t::RETCODE_OK) {
      if (i.valid_data) {
        deadline_.sample(monotonic_ns());
        return true;
      }
    }
    return false;
  }

  // Drains the reader and keeps the newest valid sample; false if none came. Allocation-free for @final types.
  bool take_latest(Data& out) {
    bool got = false;
    while (take(scratch_)) {
      out = scratch_;
      got = true;
    }
    return got;
  }

  // Counts the stream's deadline misses up to `now_ns` (topics.hpp, deadline_s) into health() and reports new
  // ones as the listener reports DDS's (an event at once, then at most one a second). One thread checks a reader.
  uint64_t check_deadline(int64_t now_ns) override {
    const uint64_t fresh = deadline_.check(now_ns);
    if (fresh) listener_->deadline_missed(deadline_.missed());
    return fresh;
  }

  HealthSnapshot health() const { return listener_->health().snapshot(); }
  void set_deadline_events(bool on) { listener_->set_deadline_events(on); }
  int matched() const { return listener_->health().matched.load(); }
  eprosima::fastdds::dds::DataReader* get() const { return reader_; }

 private:
  Participant& participant_;
  eprosima::fastdds::dds::Subscriber* subscriber_;
  std::unique_ptr<ReaderHealthListener> listener_;
  mf::diagnostics::StreamDeadline deadline_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  eprosima::fastdds::dds::WaitSet waitset_;
  eprosima::fastdds::dds::ConditionSeq active_;
  eprosima::fastdds::dds::StatusMask mask_;
  Data scratch_{};
};

// mf/coil_feedback as the controller takes it, the sections' reports only: a section sends one at least every
// 10 ms (common/drive/feedback_schedule.hpp, kReportPeriodNs), so their deadline is two of those, not the
// stream's 5 ms (a resting section would count a miss every report). The controller's own silence check
// (controller.section_report_timeout_s) is what shuts off. The sim takes every sample with the same deadline.
inline constexpr TopicSpec kSectionReportsTopic{kCoilFeedbackTopic.name, kCoilFeedbackTopic.writer_profile,
                                                kCoilFeedbackTopic.reader_profile, kCoilFeedbackTopic.stream, 0.020};

// The filter the controller uses to receive the sections' reports only (section_filter.hpp).
inline ContentFilter section_report_filter(const TopicSpec& spec) {
  return {std::string(spec.name) + "/reports", "report = TRUE", {}, kSectionReportFilterClass};
}

// The filter a per-mover service uses to receive its own mover's samples only (section_filter.hpp: the leading
// key), so that a loop woken by a sample is woken by its mover's.
inline ContentFilter mover_filter(const TopicSpec& spec, unsigned mover_id) {
  return {std::string(spec.name) + "/mover" + std::to_string(mover_id), "mover_id = %0", {std::to_string(mover_id)},
          kSectionFilterClass};
}

// The filter an amplifier uses to receive its own section's samples only (section_filter.hpp).
inline ContentFilter section_filter(const TopicSpec& spec, unsigned section_id) {
  return {std::string(spec.name) + "/section" + std::to_string(section_id), "section_id = %0",
          {std::to_string(section_id)}, "MAGFLOOR_SECTION"};
}

}  // namespace mf::dds
