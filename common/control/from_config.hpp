#pragma once
// ControllerSettings from an installation (validated at load): Table 4.1 gains, §4.2 derivative, §4.3 allocation,
// §3.4.2 shut-offs, §7.1 estimator.
#include "common/config/magfloor_config.pb.h"
#include "common/control/controller.hpp"
#include "common/control/lift_check.hpp"

namespace mf::control {

Vector6 axis_values(const mf::config::AxisValues& v);
ControllerSettings controller_settings(const mf::config::Installation& inst, int mover_index = 0);
// The mover's weight, the coils' resistance and the supplies of the sections, for the planner's lift check.
LiftCheckSettings lift_check_settings(const mf::config::Installation& inst, int mover_index = 0);

}  // namespace mf::control
