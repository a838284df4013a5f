#pragma once
// Publishes EventRecords on mf/events from its own thread, so that listeners and cores can post without
// blocking on DDS. Events are also logged. Nothing is dropped unless 1024 are queued (then counted).
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

#include "common/dds/event_sink.hpp"
#include "common/dds/participant.hpp"

namespace mf::dds {

class EventPublisher : public EventSink {
 public:
  EventPublisher(Participant& participant, std::string source);
  ~EventPublisher() override;
  void post(EventRecord event) override;
  uint64_t dropped() const;
  // Waits (bounded) until every posted event was written.
  void flush(std::chrono::milliseconds timeout);

 private:
  void run();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mf::dds
