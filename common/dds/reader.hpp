#pragma once
// A typed DataReader made from the topic's XML profile, optionally through a ContentFilteredTopic, with its
// health counted and reported. Samples are taken by the service's own thread (wait_for_data / take_latest),
// never in a listener.
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "common/dds/listeners.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/topics.hpp"

namespace mf::dds {

struct ContentFilter {
  std::string name;                     // unique per participant, e.g. "mf/coil_targets/section3"
  std::string expression;               // DDS SQL, e.g. "section_id = %0"
  std::vector<std::string> parameters;
  std::string filter_class;             // empty: DDS SQL; else a registered filter class
};

template <class PubSubT>
class Reader {
 public:
  using Data = typename PubSubT::type;
  using QosOverride = std::function<void(eprosima::fastdds::dds::DataReaderQos&)>;

  Reader(Participant& participant, const TopicSpec& spec, EventSink* events = nullptr,
         const ContentFilter* filter = nullptr, const QosOverride& override_qos = {})
      : subscriber_(participant.subscriber()),
        listener_(std::make_unique<ReaderHealthListener>(std::string(spec.name), events, filter == nullptr)) {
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
    reader_ = subscriber_->create_datareader(description, qos, listener_.get(), mask);
    if (!reader_) throw DdsError("could not create a reader on " + std::string(spec.name));
    reader_->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
    waitset_.attach_condition(reader_->get_statuscondition());
  }
  ~Reader() {
    waitset_.detach_condition(reader_->get_statuscondition());
    subscriber_->delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Blocks the calling (non-real-time) thread until data is available or the timeout passes.
  bool wait_for_data(std::chrono::nanoseconds timeout) {
    eprosima::fastdds::dds::ConditionSeq active;
    const auto ns = timeout.count();
    const eprosima::fastrtps::Duration_t d(static_cast<int32_t>(ns / 1'000'000'000),
                                           static_cast<uint32_t>(ns % 1'000'000'000));
    return waitset_.wait(active, d) == ReturnCode_t::RETCODE_OK;
  }

  // The next valid sample, if any. `info` gets its SampleInfo.
  bool take(Data& out, eprosima::fastdds::dds::SampleInfo* info = nullptr) {
    eprosima::fastdds::dds::SampleInfo local;
    eprosima::fastdds::dds::SampleInfo& i = info ? *info : local;
    while (reader_->take_next_sample(&out, &i) == ReturnCode_t::RETCODE_OK) {
      if (i.valid_data) return true;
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

  HealthSnapshot health() const { return listener_->health().snapshot(); }
  void set_deadline_events(bool on) { listener_->set_deadline_events(on); }
  int matched() const { return listener_->health().matched.load(); }
  eprosima::fastdds::dds::DataReader* get() const { return reader_; }

 private:
  eprosima::fastdds::dds::Subscriber* subscriber_;
  std::unique_ptr<ReaderHealthListener> listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  eprosima::fastdds::dds::WaitSet waitset_;
  Data scratch_{};
};

// The filter an amplifier uses to receive its own section's samples only (section_filter.hpp).
inline ContentFilter section_filter(const TopicSpec& spec, unsigned section_id) {
  return {std::string(spec.name) + "/section" + std::to_string(section_id), "section_id = %0",
          {std::to_string(section_id)}, "MAGFLOOR_SECTION"};
}

}  // namespace mf::dds
