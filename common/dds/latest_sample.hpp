#pragma once
// The newest sample of a topic for a loop that never calls into DDS (the amplifier's fieldbus cycle): Fast DDS's
// receive thread (the feed, common/realtime/thread_policy.hpp) takes each arriving sample into a triple buffer,
// and the loop takes the newest whole one without waiting. Nothing else happens on the receive thread.
#include <atomic>
#include <functional>

#include "common/dds/reader.hpp"
#include "common/realtime/triple_buffer.hpp"

namespace mf::dds {

template <class PubSubT>
class LatestSample {
 public:
  using Data = typename PubSubT::type;

  // `arrived`, if given, runs on the receive thread after each new sample is in (a loop's wake-up, no more).
  LatestSample(Participant& participant, const TopicSpec& spec, EventSink* events = nullptr,
               const ContentFilter* filter = nullptr, std::function<void()> arrived = {})
      : arrived_(std::move(arrived)), reader_(participant, spec, events, filter) {
    reader_.on_data([this] {
      if (reader_.take_latest(buffer_.write_slot())) {
        buffer_.publish();
        received_.fetch_add(1);  // sequentially consistent: a loop that checks it before sleeping sees it
        if (arrived_) arrived_();
      }
    });
  }

  // True and the newest sample in `out` if one came since the last take. Never waits, never allocates.
  bool take(Data& out) { return buffer_.take(out); }
  uint64_t received() const { return received_.load(); }
  Reader<PubSubT>& reader() { return reader_; }
  const Reader<PubSubT>& reader() const { return reader_; }

 private:
  mf::realtime::TripleBuffer<Data> buffer_;
  std::atomic<uint64_t> received_{0};
  std::function<void()> arrived_;
  Reader<PubSubT> reader_;  // last: its listener uses the buffer, so it is made after it and destroyed before it
};

}  // namespace mf::dds
