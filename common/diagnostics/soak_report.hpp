#pragma once
// What a soak (magfloor-soak, `./magfloor soak --minutes N`) found, and whether it passed: no shut-off and no
// section fail-safe while the mover was meant to levitate, every goal and shape accepted, and no service's resident
// memory grown by kRssGrowthLimitKb or more from the end of the first minute (by then every kind of diagnostics
// client has joined and left once, so later growth is a leak, not a first use) to the end. DDS-free.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mf::diagnostics {

inline constexpr int64_t kRssGrowthLimitKb = 1024;

struct SoakLoop {
  std::string instance, loop;
  uint64_t cycles = 0, overruns = 0;
  double lateness_p50_us = 0, lateness_p99_us = 0, lateness_max_us = 0;
  double longest_input_gap_ms = 0;
  int64_t lateness_max_at_ns = 0, longest_input_gap_at_ns = 0;  // CLOCK_REALTIME
};

struct SoakMemory {
  std::string instance;
  int64_t levitating_kb = 0;  // when the mover first levitated
  int64_t settled_kb = 0;     // after the first minute
  int64_t end_kb = 0;
  bool gone = false;          // the process was not there at the end
  double cpu_percent = 0;     // of one core, from when it first levitated to the end
  double realtime_cpu_percent = 0;  // the part its SCHED_FIFO threads ran
};

struct SoakStall {
  int64_t at_ns = 0;  // CLOCK_REALTIME of the witness's late wake-up
  double late_ms = 0;
};

// The host's own stalls, as a witness thread beside no loop saw them (common/realtime/host_stall_probe.hpp).
struct SoakHost {
  std::string witness;          // how the witness ran, e.g. "SCHED_FIFO 90 on CPU 0"
  uint64_t wakeups = 0;
  double max_late_ms = 0;
  int64_t max_late_at_ns = 0;   // CLOCK_REALTIME
  uint64_t late_over_5ms = 0;
  std::vector<SoakStall> stalls;  // each wake-up 5 ms or more late, oldest first
};

// A second's longest pose gap of a controller, from its loop report, when over kPoseGapLimitMs.
inline constexpr double kPoseGapLimitMs = 3.0;  // issue 17: through diagnostics, the pose gap stays <= 3 ms
struct SoakPoseGap {
  int64_t at_ns = 0;  // CLOCK_REALTIME when the gap ended
  double gap_ms = 0;
};

// A time a real-time core was held from every thread of the stack: a witness at SCHED_FIFO 99 on it woke late
// (common/realtime/host_stall_probe.hpp), so the host held the vCPU, or an interrupt or the kernel the core.
struct SoakCoreStall {
  int cpu = -1;
  int64_t at_ns = 0;  // CLOCK_REALTIME when the core came back
  double length_ms = 0;
};

struct SoakEvent {
  int64_t at_ns = 0;  // CLOCK_REALTIME when it was raised; 0: not known
  std::string text;
};

struct SoakReport {
  std::string installation;
  double minutes = 0;
  int shutoffs = 0, failsafes = 0;
  std::vector<SoakEvent> events;    // shut-offs, fail-safes, failed diagnostics, the stack's end
  int motions = 0, motions_refused = 0;
  int diagnostics_rounds = 0, diagnostics_failed = 0;
  int recorder_rounds_with_drops = 0;  // the recorder's own readers missed samples (reported, not failed)
  double longest_pose_gap_ms = 0;   // the controller's, while levitating
  std::vector<SoakLoop> loops;
  std::vector<SoakMemory> memory;
  SoakHost host;
  std::vector<SoakPoseGap> pose_gaps;      // over kPoseGapLimitMs, oldest first
  std::string core_witness;                // "a witness thread SCHED_FIFO 99 on CPU 1, above the loops"
  std::vector<SoakCoreStall> core_stalls;  // oldest first (each witness's last kKeptStalls)

  // How much of a pose gap the host held a real-time core (its core stalls' overlap with the gap, plus 1 ms on
  // either side for the pipeline from the plant to the controller), ms.
  double host_share_ms(const SoakPoseGap& g) const;
  // The longest pose gap less the host's share in it: what the stack itself let the pose go without.
  double longest_pose_gap_of_the_stack_ms() const;

  // The host's longest stall from 1 s before `at_ns` to 100 ms after (a shut-off it caused is raised within a
  // few cycles of the host's return); nullptr if the witness saw none 5 ms or longer.
  const SoakStall* host_stall_near(int64_t at_ns) const;
  // Why it failed, one line each; empty when it passed.
  std::vector<std::string> failures() const;
  nlohmann::json to_json() const;
  std::string to_text() const;
};

}  // namespace mf::diagnostics
