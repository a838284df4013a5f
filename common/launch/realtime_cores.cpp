#include "common/launch/realtime_cores.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "common/realtime/thread_policy.hpp"

namespace mf::launch {

RealtimeCores local_realtime_cores(const mf::config::Installation& installation, const std::vector<int>& online_cpus,
                                   const char* rt_cpus_env) {
  if (rt_cpus_env && *rt_cpus_env) return {rt_cpus_env, "MAGFLOOR_RT_CPUS"};
  const size_t asked = installation.simulation().realtime_cores();
  const size_t given = std::clamp<size_t>(asked, 1, std::max<size_t>(online_cpus.size(), 1));
  const std::vector<int> last(online_cpus.end() - static_cast<std::ptrdiff_t>(std::min(given, online_cpus.size())),
                              online_cpus.end());
  std::string why = fmt::format("{}'s simulation.realtime_cores: {}", installation.name(), asked);
  if (given < asked) why += fmt::format(", this host has {}", online_cpus.size());
  return {last.empty() ? "0" : mf::realtime::cpu_list_text(last), why};
}

}  // namespace mf::launch
