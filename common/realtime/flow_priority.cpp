#include "common/realtime/flow_priority.hpp"

#include <array>
#include <utility>

namespace mf::realtime {

int loop_priority_of(std::string_view service) {
  static constexpr std::array<std::pair<std::string_view, int>, 6> kFlow{{
      {"camera-gw", kHighestLoopPriority},
      {"laser-gw", kHighestLoopPriority},
      {"pose-fusion", kHighestLoopPriority - 1},
      {"controller", kHighestLoopPriority - 2},
      {"amplifier", kHighestLoopPriority - 3},
      {"sim", kHighestLoopPriority - 4},
  }};
  for (const auto& [name, priority] : kFlow)
    if (name == service) return priority;
  return kLowestLoopPriority;
}

}  // namespace mf::realtime
