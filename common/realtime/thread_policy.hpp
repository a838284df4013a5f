#pragma once
// One real-time policy for every thread of a service (DESIGN.md, "Threads, CPU and time"). Each thread is of one
// class, and the class alone decides its scheduling and its cores:
//   loop   - a control loop: the fieldbus cycle, the controller's cycle, the plant, a gateway's socket loop.
//   feed   - a receive thread that hands a loop its samples: Fast DDS's thread on the process's stream port
//            (common/dds/participant.hpp).
//   transport - the threads Fast DDS makes with a participant (common/dds/participant.hpp): its event thread and the
//            receive threads of its discovery and default ports. They take locks the loops take too, and a holder
//            preempted by a busy normal thread kept a loop waiting (traced: when a tool joined, pose-fusion's thread
//            answering it held what the fusion loop needed and waited 4.9 ms for its core among a dozen normal
//            threads; the pose stopped 5.2 ms). SCHED_FIFO kTransportPriority, the lowest, on the cores the loops do
//            not use: nothing normal preempts a holder, and a loop never waits behind one on its own core.
//            Prototype, `ctl` joining and leaving 25 times: 14 pose-gap warnings (worst 6 cycles) at normal
//            scheduling, 0 with these at SCHED_FIFO 1.
//   helper - everything else: commands, logging, file I/O, the ILC's FFT, threads DDS makes later. Normal
//            scheduling on any core, so that nothing that can take long ever holds a real-time core.
// Loops and feeds run SCHED_FIFO on the real-time cores, a service's all at its one priority (flow_priority.hpp:
// 85 for the sensor gateways down to 80 for a service outside the pose's flow): within a service each runs its
// short cycle to its end, in the order they were woken. A higher priority for the woken thread would preempt its
// waker in the middle of the hand-over (Fast DDS notifies its shared-memory ports and wait-sets under their locks),
// and each sample would cost two more context switches (measured: a relay's receive thread woke 2200 times a second
// for 1000 samples with the feed above the loops, 1100 at one priority); so the ranks descend along the flow.
// Real-time classes are granted where the process may (root, CAP_SYS_NICE, an rtprio limit; the systemd units and
// the compose file grant it) and MAGFLOOR_REALTIME is not "off"; otherwise the thread stays at normal scheduling
// and the table says why. The real-time cores are MAGFLOOR_RT_CPUS ("1", "2-3", "0,2"; magfloor-launch sets it for
// an installation's services from its simulation.realtime_cores, common/launch/realtime_cores.hpp) or else the last
// online CPU: one core carries the loops and the feeds, whose wake-ups are then cheap (a wake-up on the same core
// costs a few µs here, one that crosses to an idle core some 40 µs), and the rest of the host keeps the others.
#include <sys/types.h>

#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace mf::realtime {

// kKeepAwake: the SCHED_IDLE spinner that keeps a real-time core from halting (core_keep_awake.hpp), not placed
// by the policy but known to it, so that settle_unplaced() leaves it alone.
enum class ThreadClass { kLoop, kFeed, kTransport, kHelper, kKeepAwake };

const char* thread_class_name(ThreadClass c);  // "loop", "feed", "transport", "helper", "keep-awake"

inline constexpr int kTransportPriority = 1;
// Helpers stay at normal scheduling, but at this nice value where permitted: a thread Fast DDS makes after the
// participant, or a command that writes, can hold a lock the loops take too, and at nice 0 a busy process
// beside them could preempt such a holder for tens of ms while the loop waits (seen: a spy joining during a build
// beside the soak, the targets stopped for 25 ms, the section failed safe). At -10 the scheduler gives a holder
// about nine tenths of a core against a nice-0 process, so it is through within a slice.
inline constexpr int kHelperNice = -10;

// What a thread got: for the log and the table.
struct Placement {
  ThreadClass thread_class = ThreadClass::kHelper;
  bool realtime = false;  // SCHED_FIFO granted
  int priority = 0;       // its SCHED_FIFO priority, 0 when normal
  int nice = 0;           // a helper's nice value
  std::string cpus;       // its affinity, e.g. "1" or "0-1"
  std::string note;       // why it is not what its class asks for, if it is not
  std::string text() const;  // "loop, SCHED_FIFO 84 on CPU 1" or "loop, normal scheduling (no real-time permission)"
};

// This process's threads (/proc/self/task), sorted.
std::vector<pid_t> own_thread_ids();
// The calling thread's kernel id (gettid). Async-signal-safe.
pid_t own_tid();
// The first line of /proc/self/task/<tid>/<file> ("comm", "stat", "wchan", "syscall"); empty if the thread is gone.
std::string task_file_line(pid_t tid, const std::string& file);
// Thread `tid` of this process as the kernel names it (its comm); empty if it is gone.
std::string thread_name(pid_t tid);
// "SCHED_FIFO 80", "normal" or "normal, nice -10": how the kernel schedules `tid` now.
std::string scheduling_of(pid_t tid);
// The CPUs thread or process `tid` may run on, sorted; empty if it is gone.
std::vector<int> affinity_of(pid_t tid);
// Lets `tid` run on `cpus` only; false (errno set) if the kernel refuses.
bool set_affinity(pid_t tid, const std::vector<int>& cpus);

// The CPUs a list such as "1", "2-3" or "0,2-3" names; empty if the text is not such a list.
std::vector<int> parse_cpu_list(const std::string& text);
// "0-1", "1", "0,2".
std::string cpu_list_text(const std::vector<int>& cpus);

class ThreadPolicy {
 public:
  // The process's one policy.
  static ThreadPolicy& instance();

  // The service this process runs: its loops and feeds take loop_priority_of(service) (flow_priority.hpp), from
  // here on. Before the first placement (Runtime::main does it); a process that never says runs at
  // kLowestLoopPriority.
  void set_service(std::string_view service);
  int loop_priority() const;

  // The calling thread joins `thread_class`, under `name` (shown in the table, top and /proc; 15 characters kept).
  Placement enter(const std::string& name, ThreadClass thread_class);
  // A thread that set its own scheduling (the keep-awake spinner): recorded for the table, never re-placed.
  void adopt(pid_t tid, const std::string& name, ThreadClass thread_class);
  // Another thread of this process (a DDS receive thread, found by its id).
  Placement place(pid_t tid, const std::string& name, ThreadClass thread_class);
  // The calling thread's placement once more, if it has one (placed or entered; an adopted keep-awake spinner sets
  // its own): for a thread that changed its own scheduling for a while and now gives it back (the filter gate's
  // discovery thread), which must not give back what it had before a placement that came in between. False if the
  // policy never placed it.
  bool reapply_own();

  // Locks the process's memory as it is touched (mlockall with MCL_ONFAULT: the shared-memory mappings of a dozen
  // peers are not faulted in at once), keeps freed heap instead of returning it, and reports what it got. Once.
  std::string lock_memory();
  // Every thread not placed so far becomes a helper: a thread inherits its creator's scheduling and cores, so one
  // that DDS started from a loop would otherwise run real-time. Returns how many it moved.
  int settle_unplaced();
  // Touches `bytes` of the calling thread's stack, so that the loop never faults on it.
  static void prefault_stack(size_t bytes = 256 * 1024);

  // The threads placed in `thread_class` so far (by enter, adopt or place).
  std::vector<pid_t> threads_of(ThreadClass thread_class) const;

  const std::vector<int>& realtime_cpus() const { return realtime_cpus_; }
  const std::vector<int>& all_cpus() const { return all_cpus_; }
  // The cores the loops do not use (every core, when they use all): the transport threads'.
  const std::vector<int>& other_cpus() const { return other_cpus_; }
  bool realtime_permitted() const;

  // Every thread of the process with its class (helper unless placed), policy, priority and CPUs as the kernel has
  // them now: the table a service logs at start.
  std::string table() const;

 private:
  ThreadPolicy();
  Placement apply(pid_t tid, ThreadClass thread_class);

  struct Known {
    pid_t tid;
    std::string name;
    ThreadClass thread_class;
  };
  mutable std::mutex mutex_;
  std::vector<Known> known_;
  std::vector<int> realtime_cpus_;
  std::vector<int> all_cpus_;
  std::vector<int> other_cpus_;
  int loop_priority_;
  std::string memory_;
};

}  // namespace mf::realtime
