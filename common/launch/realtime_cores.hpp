#pragma once
// Which CPUs carry the loops when magfloor-launch runs every service of an installation on this host: the
// installation's simulation.realtime_cores (the last ones online), unless MAGFLOOR_RT_CPUS names them. The launcher
// hands the answer to its services as MAGFLOOR_RT_CPUS, which their thread policy reads
// (common/realtime/thread_policy.hpp).
#include <string>
#include <vector>

#include "common/config/magfloor_config.pb.h"

namespace mf::launch {

struct RealtimeCores {
  std::string cpus;  // as MAGFLOOR_RT_CPUS takes them: "1", "0-1"
  std::string why;   // for the launcher's log: where the choice came from
};

// `online_cpus`: the CPUs this process may use, sorted; `rt_cpus_env`: MAGFLOOR_RT_CPUS, or null.
RealtimeCores local_realtime_cores(const mf::config::Installation& installation, const std::vector<int>& online_cpus,
                                   const char* rt_cpus_env);

}  // namespace mf::launch
