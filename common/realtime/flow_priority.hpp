#pragma once
// The SCHED_FIFO priority of a service's loops and feeds, from where the service stands in the flow that carries a
// frame of the world to the coils: gateway -> pose fusion -> controller -> amplifier -> (the coils) -> the plant.
// A stage earlier in the flow runs above every later one, so that a frame is never queued behind work that does not
// bring it nearer the coils, and a hand-over goes down the ranks (a writer is never preempted by the reader it wakes
// while it still holds the port's lock; thread_policy.hpp). At one priority for all, after the host held the
// real-time core for a millisecond every loop was due at once and the frame waited its turn behind the fieldbus
// cycle, the planner and the plant (traced: 1.74 ms from datagram to controller, 0.26 ms when the core is free).
// The planner's reference is held by the controller between samples: it comes last.
#include <string_view>

namespace mf::realtime {

inline constexpr int kLowestLoopPriority = 80;   // a service not in the flow (planner, supervisor, tools)
inline constexpr int kHighestLoopPriority = 85;  // the sensor gateways

// camera-gw and laser-gw 85, pose-fusion 84, controller 83, amplifier 82, sim 81, any other service 80.
int loop_priority_of(std::string_view service);

}  // namespace mf::realtime
