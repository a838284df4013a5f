#pragma once
// A typed DataWriter made from the topic's XML profile, with its health counted and reported.
#include <chrono>
#include <functional>
#include <memory>
#include <thread>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>

#include "common/dds/filter_gate.hpp"
#include "common/dds/listeners.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/topics.hpp"

namespace mf::dds {

template <class PubSubT>
class Writer {
 public:
  using Data = typename PubSubT::type;
  using QosOverride = std::function<void(eprosima::fastdds::dds::DataWriterQos&)>;

  // `events` may be null (the events writer itself). `override_qos` changes the profile's QoS after it is fetched.
  Writer(Participant& participant, const TopicSpec& spec, EventSink* events = nullptr, const QosOverride& override_qos = {})
      : publisher_(participant.publisher()),
        stream_(spec.stream),
        listener_(std::make_unique<WriterHealthListener>(std::string(spec.name), events)) {
    namespace fdds = eprosima::fastdds::dds;
    auto* topic = participant.topic<PubSubT>(spec.name);
    gate_ = &filter_gate(topic->get_type_name());
    listener_->set_filter_gate(gate_);
    fdds::DataWriterQos qos;
    if (publisher_->get_datawriter_qos_from_profile(std::string(spec.writer_profile), qos) != ReturnCode_t::RETCODE_OK)
      throw DdsError("writer profile '" + std::string(spec.writer_profile) + "' is not in the QoS file");
    if (override_qos) override_qos(qos);
    writer_ = publisher_->create_datawriter(topic, qos, listener_.get(), fdds::StatusMask::all());
    if (!writer_) {
      const std::string why = participant.permission_refusal(spec.name, true);
      throw DdsError("could not create a writer on " + std::string(spec.name) + (why.empty() ? "" : ": " + why));
    }
  }
  ~Writer() {
    publisher_->delete_datawriter(writer_);
    gate_->open();  // the writer's own filters, deleted with it, closed it
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Synchronous write (the 1 kHz path publishes synchronously). False if DDS refused the sample, or if it was a
  // stream's and skipped because a remote reader's filter was changing at that instant (filter_gate.hpp; skipped()
  // counts them: the loop's next sample follows a cycle later).
  bool write(const Data& sample) {
    while (!gate_->enter()) {
      if (stream_) return false;
      // Not a stream: a command, a reply, an event. Never skipped: it waits out the change (kGateStaleNs at most).
      std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
    const bool written = writer_->write(const_cast<Data*>(&sample));
    gate_->leave();
    return written;
  }
  // Tells readers the instance (key) is gone, e.g. on a clean stop.
  bool dispose(const Data& sample) {
    return writer_->dispose(const_cast<Data*>(&sample), eprosima::fastrtps::rtps::InstanceHandle_t()) ==
           ReturnCode_t::RETCODE_OK;
  }

  HealthSnapshot health() const { return listener_->health().snapshot(); }
  void set_deadline_events(bool on) { listener_->set_deadline_events(on); }
  int matched() const { return listener_->health().matched.load(); }
  // Writes of this topic's type in this process skipped at a filter change (the gate is per type).
  uint64_t skipped() const { return gate_->skipped(); }

  // Waits until at least `readers` readers matched; false on timeout.
  bool wait_for_readers(int readers, std::chrono::milliseconds timeout) const {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (matched() < readers) {
      if (std::chrono::steady_clock::now() > until) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return true;
  }

  eprosima::fastdds::dds::DataWriter* get() const { return writer_; }

 private:
  eprosima::fastdds::dds::Publisher* publisher_;
  bool stream_;
  std::unique_ptr<WriterHealthListener> listener_;
  FilterGate* gate_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace mf::dds
