#pragma once
// Requests from ordinary threads to a real-time loop, carried out by the loop between two cycles: the controller's
// and the planner's commands. ask() hands a request over and waits (bounded) for its verdict; several askers (the
// command thread, the controller's start-up sequencer) queue on ask()'s own lock, so that none overwrites a request
// another is waiting on. The loop's poll() never waits: it try_locks, and carries out at most one request a cycle.
// A request the loop did not take within the timeout is withdrawn whole: taken and answered, or not taken at all.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>

namespace mf::realtime {

template <class Request, class Verdict>
class Mailbox {
 public:
  // The verdict the loop gave `request`, or nullopt if the loop did not take it within `timeout`.
  std::optional<Verdict> ask(Request& request, std::chrono::milliseconds timeout) {
    std::lock_guard one_asker(askers_);
    std::unique_lock lock(slot_);
    pending_ = &request;
    answered_ = false;
    if (!answered_cv_.wait_for(lock, timeout, [this] { return answered_; })) {
      pending_ = nullptr;  // under the lock the loop applies with: it is not half done
      return std::nullopt;
    }
    return std::move(verdict_);
  }

  // On the loop: carries out the waiting request, if any, with `apply(request) -> Verdict`. Never blocks; false when
  // there was none (or an asker held the slot just then: the request is taken next cycle).
  template <class Apply>
  bool poll(Apply&& apply) {
    std::unique_lock lock(slot_, std::try_to_lock);
    if (!lock.owns_lock() || pending_ == nullptr) return false;
    verdict_ = apply(*pending_);
    pending_ = nullptr;
    answered_ = true;
    lock.unlock();
    answered_cv_.notify_all();
    return true;
  }

 private:
  std::mutex askers_;
  std::mutex slot_;
  std::condition_variable answered_cv_;
  Request* pending_ = nullptr;
  bool answered_ = false;
  Verdict verdict_{};
};

}  // namespace mf::realtime
