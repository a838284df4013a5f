#pragma once
// Keeps each real-time core from halting when it has nothing to run: one SCHED_IDLE thread per core spins (plain
// instructions, no pause: see the .cpp), so that the core is never idle (what idle=poll does on a real-time host)
// and yields at once to any other thread. Why: on this project's virtual machines a halted vCPU is woken late by
// its host. Measured with `perf sched timehist -C 1` under the 16-process MagFloor stack: once a second the
// real-time core sat idle for 20-27 ms while its fieldbus loops had been woken 44 ms earlier. With a spinner,
// cyclictest on that core went from 50 us mean / 7.9 ms worst to 26 us / 2.0 ms, and the prototype soak's loop
// lateness p99 from 304-386 us to 136-282 us. (It does not make the MagFloor hold: see issue 17's note.) A halt
// costs wake-up latency on bare metal too (C-states).
// One spinner per core per host: whichever process holds the core's lock file (flock on /dev/shm) runs it, and
// when that process goes another takes over at its next poll(). MAGFLOOR_KEEP_AWAKE=off turns it off.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace mf::realtime {

// When the spinner steps aside. The kernel's fair server (Linux 6.12 on) runs the normal and idle threads of a core
// for 50 ms, ahead of every real-time thread, once they have been starved for most of a second: a spinner always
// runnable on a core whose loops hold it 95 % of a second would buy each of those seconds a 50 ms stall of every
// loop there (traced: 51-53 ms of mf-keepawake on the real-time core once a second, the MagFloor on one core). So
// the spinner watches its own share of the core, and when the threads above it have left it less than the server's
// own share (50 ms a second) over half a second, it sleeps one server period: the core is then busy anyway, and
// nothing is left for the server to boost. Not sooner: asleep, it lets the core halt, and a halted vCPU here was
// once woken 83 ms late.
class SpinShare {
 public:
  static constexpr int64_t kWindowNs = 500'000'000;
  static constexpr double kMinShare = 0.05;
  static constexpr int64_t kStepAsideNs = 1'000'000'000;  // the fair server's period
  enum class Verdict { kSpin, kStepAside };

  SpinShare(int64_t now_ns, int64_t cpu_ns) : window_start_ns_(now_ns), window_cpu_ns_(cpu_ns) {}
  // After each run of spins: the monotonic clock and the spinner's own CPU time.
  Verdict update(int64_t now_ns, int64_t cpu_ns);
  bool window_full(int64_t now_ns) const { return now_ns - window_start_ns_ >= kWindowNs; }
  // A new window from here: after the spinner has stepped aside.
  void restart(int64_t now_ns, int64_t cpu_ns) {
    window_start_ns_ = now_ns;
    window_cpu_ns_ = cpu_ns;
  }
  uint64_t steps_aside() const { return steps_aside_; }

 private:
  int64_t window_start_ns_;
  int64_t window_cpu_ns_;
  uint64_t steps_aside_ = 0;
};

// The real-time cores to keep awake: all of them, unless they are every CPU the host has, then none. A spinner keeps
// its vCPU busy to the host all the time; with every vCPU so, this host held one of them from the whole stack
// 4-10 ms at a time, far more often (the MagFloor, two real-time cores of two, 20 minutes each on one boot: with two
// spinners 823 holds of 0.5 ms or more, at most 9.8 ms, 115 seconds with a pose gap over 3 ms, /proc/stat steal 10x;
// without, 28 holds, at most 3.0 ms, 4 such seconds, and 23 % of a core less real-time CPU). With one core of two
// kept awake (the prototype) the host leaves it alone: its traced soak had no hole over 2 ms on either CPU.
std::vector<int> cores_to_keep_awake(const std::vector<int>& realtime_cpus, int host_cpus);

class CoreKeepAwake {
 public:
  CoreKeepAwake() = default;
  ~CoreKeepAwake();  // stops the spinners and releases their cores
  CoreKeepAwake(const CoreKeepAwake&) = delete;
  CoreKeepAwake& operator=(const CoreKeepAwake&) = delete;

  // Takes over every core of `cpus` whose lock no process holds, and starts its spinner. Cheap when there is
  // nothing to take (one flock attempt per core); call about once a second, off any real-time path.
  // Returns the cores this call took.
  std::vector<int> poll(const std::vector<int>& cpus);
  // The cores whose spinners this object runs.
  std::vector<int> held() const;
  // How often its spinners have stepped aside (SpinShare) since they started: each time, other threads (the
  // loops, or normal ones) had held a core 95 % of half a second.
  uint64_t steps_aside() const;
  // False when MAGFLOOR_KEEP_AWAKE is "off".
  static bool enabled_by_environment();
  // The lock file of `cpu` (under MAGFLOOR_KEEP_AWAKE_DIR, else /dev/shm).
  static std::string lock_path(int cpu);

 private:
  struct Spinner {
    int cpu = -1;
    int lock_fd = -1;
    std::atomic<bool> stop{false};
    std::atomic<uint64_t> steps_aside{0};  // its SpinShare's count, published by the spinner
    std::thread thread;
  };
  std::vector<std::unique_ptr<Spinner>> spinners_;
};

}  // namespace mf::realtime
