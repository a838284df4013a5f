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
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace mf::realtime {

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
  // False when MAGFLOOR_KEEP_AWAKE is "off".
  static bool enabled_by_environment();
  // The lock file of `cpu` (under MAGFLOOR_KEEP_AWAKE_DIR, else /dev/shm).
  static std::string lock_path(int cpu);

 private:
  struct Spinner {
    int cpu = -1;
    int lock_fd = -1;
    std::atomic<bool> stop{false};
    std::thread thread;
  };
  std::vector<std::unique_ptr<Spinner>> spinners_;
};

}  // namespace mf::realtime
