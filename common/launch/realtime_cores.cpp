#include "common/launch/realtime_cores.hpp"

#include <algorithm>
#include <cstddef>

#include <fmt/format.h>

#include "common/realtime/thread_policy.hpp"

namespace mf::launch {

RealtimeCores local_realtime_cores(const mf::config::Installation& installation, const std::vector<int>& online_cpus,
                                   const char* rt_cpus_env) {
  if (rt_cpus_env && *rt_cpus_env) return {rt_cpus_env, "MAGFLOOR_RT_CPUS"};
  const size_t asked = installation.simulation().realtime_cores();  // at least 1 (the schema's bound)
  const size_t given = std::min(asked, online_cpus.size());
  std::string why = fmt::format("{}'s simulation.realtime_cores: {}", installation.name(), asked);
  if (given < asked) why += fmt::format(", this host has {}", online_cpus.size());
  if (given == 0) return {"0", why};
  const std::vector<int> last(online_cpus.end() - static_cast<std::ptrdiff_t>(given), online_cpus.end());
  return {mf::realtime::cpu_list_text(last), why};
}

}  // namespace mf::launch
