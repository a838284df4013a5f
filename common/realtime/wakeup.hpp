#pragma once
// One thread wakes another: post() from any thread (a loop, a receive thread) never blocks, and costs a futex
// wake only when the other waits; wait_for() sleeps until posted or the timeout passes. A POSIX semaphore, not
// std::counting_semaphore: libstdc++ 12's timed acquire spins on sched_yield before it sleeps, which on this
// project's VM made an idle amplifier's fieldbus thread spend a fifth of its time in sched_yield.
#include <semaphore.h>
#include <time.h>

#include <cerrno>
#include <chrono>

namespace mf::realtime {

class Wakeup {
 public:
  Wakeup() { sem_init(&sem_, 0, 0); }
  ~Wakeup() { sem_destroy(&sem_); }
  Wakeup(const Wakeup&) = delete;
  Wakeup& operator=(const Wakeup&) = delete;

  void post() { sem_post(&sem_); }
  // True if posted (once: each post wakes one wait), false on timeout.
  bool wait_for(std::chrono::nanoseconds timeout) {
    timespec until{};
    clock_gettime(CLOCK_MONOTONIC, &until);
    const int64_t ns = until.tv_nsec + timeout.count();
    until.tv_sec += static_cast<time_t>(ns / 1'000'000'000);
    until.tv_nsec = static_cast<long>(ns % 1'000'000'000);
    while (sem_clockwait(&sem_, CLOCK_MONOTONIC, &until) != 0)
      if (errno != EINTR) return false;
    return true;
  }
  // Takes every post not yet waited for; true if there was one.
  bool drain() {
    bool any = false;
    while (sem_trywait(&sem_) == 0) any = true;
    return any;
  }

 private:
  sem_t sem_;
};

}  // namespace mf::realtime
