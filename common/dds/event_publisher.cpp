#include "common/dds/event_publisher.hpp"

#include <spdlog/spdlog.h>

#include "common/dds/clock.hpp"
#include "common/dds/writer.hpp"
#include "common/translate/events.hpp"
#include "systemPubSubTypes.h"

namespace mf::dds {

struct EventPublisher::Impl {
  Impl(Participant& p, std::string s) : writer(p, kEventsTopic), source(std::move(s)) {}
  Writer<mf::msg::EventPubSubType> writer;
  std::string source;
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<EventRecord> queue;
  uint64_t dropped = 0;
  size_t in_flight = 0;
  bool stop = false;
  std::thread thread;
};

EventPublisher::EventPublisher(Participant& participant, std::string source)
    : impl_(std::make_unique<Impl>(participant, std::move(source))) {
  impl_->thread = std::thread([this] { run(); });
}

EventPublisher::~EventPublisher() {
  flush(std::chrono::milliseconds(200));
  {
    std::lock_guard lock(impl_->mutex);
    impl_->stop = true;
  }
  impl_->cv.notify_all();
  impl_->thread.join();
}

void EventPublisher::post(EventRecord event) {
  {
    std::lock_guard lock(impl_->mutex);
    if (impl_->queue.size() >= 1024) {
      impl_->queue.pop_front();
      ++impl_->dropped;
    }
    impl_->queue.push_back(std::move(event));
  }
  impl_->cv.notify_all();  // a flush() may wait on the same condition: notify_one could wake it instead of run()
}

uint64_t EventPublisher::dropped() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->dropped;
}

void EventPublisher::flush(std::chrono::milliseconds timeout) {
  std::unique_lock lock(impl_->mutex);
  impl_->cv.wait_for(lock, timeout, [this] { return impl_->queue.empty() && impl_->in_flight == 0; });
}

void EventPublisher::run() {
  std::unique_lock lock(impl_->mutex);
  while (true) {
    impl_->cv.wait(lock, [this] { return impl_->stop || !impl_->queue.empty(); });
    if (impl_->queue.empty() && impl_->stop) return;
    EventRecord event = std::move(impl_->queue.front());
    impl_->queue.pop_front();
    ++impl_->in_flight;
    lock.unlock();
    const auto level = event.severity == EventSeverity::kInfo      ? spdlog::level::info
                       : event.severity == EventSeverity::kWarning ? spdlog::level::warn
                                                                   : spdlog::level::err;
    spdlog::log(level, "event [{}] {}", mf::translate::kind_name(event.kind), event.text);
    impl_->writer.write(mf::translate::to_msg(event, impl_->source, wall_ns()));
    lock.lock();
    --impl_->in_flight;
    impl_->cv.notify_all();
  }
}

}  // namespace mf::dds
