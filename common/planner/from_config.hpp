#pragma once
// The planner's parameters from an installation (declared once in common/config/magfloor_config.proto).
#include "common/config/magfloor_config.pb.h"
#include "common/planner/planner.hpp"

namespace mf::planner {

inline Vector6 axis_values(const mf::config::AxisValues& v) {
  Vector6 out;
  out << v.x(), v.y(), v.z(), v.alpha(), v.beta(), v.gamma();
  return out;
}

inline PlannerConfig planner_config(const mf::config::Installation& inst) {
  const auto& p = inst.planner();
  PlannerConfig c;
  c.step_s = 1.0 / p.rate_hz();
  c.max_step_m = p.max_step_m();
  c.max_step_rad = p.max_step_rad();
  c.xy_speed_m_per_s = p.max_speed_m_per_s();
  c.xy_acceleration_m_per_s2 = p.acceleration_m_per_s2();
  c.z_speed_m_per_s = p.max_speed_z_m_per_s();
  c.z_acceleration_m_per_s2 = p.acceleration_z_m_per_s2();
  c.rotation_speed_rad_per_s = p.max_speed_rad_per_s();
  c.rotation_acceleration_rad_per_s2 = p.acceleration_rad_per_s2();
  c.travel_x_m = inst.stator().travel_limit_x_m();
  c.travel_y_m = inst.stator().travel_limit_y_m();
  if (p.ilc().has_kp()) c.ilc.kp = axis_values(p.ilc().kp());
  if (p.ilc().has_kd()) c.ilc.kd = axis_values(p.ilc().kd());
  c.ilc.position_lead_steps = static_cast<int>(p.ilc().position_lead_steps());
  c.ilc.derivative_lead_steps = static_cast<int>(p.ilc().derivative_lead_steps());
  c.ilc.cutoff_hz = p.ilc().cutoff_hz();
  c.ilc.filter = p.ilc().filter_enabled();
  c.ilc.dwell_s = p.ilc().dwell_s();
  c.ilc.derivative_filter_s = inst.controller().derivative().filter_time_constant_s();
  return c;
}

// Where the planner's reference starts: over the mover's resting place, at the levitation height.
inline Vector6 start_pose(const mf::config::Installation& inst, int mover_index) {
  const auto& m = inst.movers(mover_index);
  Vector6 p;
  p << m.start_x_m(), m.start_y_m(), inst.controller().levitation_height_m(), 0, 0, m.start_yaw_rad();
  return p;
}

}  // namespace mf::planner
