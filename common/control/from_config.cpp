#include "common/control/from_config.hpp"

#include <cmath>

#include "common/geometry/box_inertia.hpp"

namespace mf::control {

Vector6 axis_values(const mf::config::AxisValues& v) {
  Vector6 out;
  out << v.x(), v.y(), v.z(), v.alpha(), v.beta(), v.gamma();
  return out;
}

ControllerSettings controller_settings(const mf::config::Installation& inst, int mover_index) {
  const auto& c = inst.controller();
  const auto& mover = inst.movers(mover_index);
  ControllerSettings s;
  s.period_s = 1.0 / c.rate_hz();
  s.gains.kp = axis_values(c.gains().kp());
  s.gains.ki = axis_values(c.gains().ki());
  s.gains.kd = axis_values(c.gains().kd());
  s.fz_bias_n = c.fz_bias_n();
  s.landing_speed_m_per_s = c.landing_speed_m_per_s();
  s.derivative.controller_period_s = s.period_s;
  s.derivative.measurement_period_s = c.derivative().measurement_period_s();
  s.derivative.filter_time_constant_s = c.derivative().filter_time_constant_s();
  s.derivative.kick_threshold << Vector6::Constant(c.derivative().kick_threshold_linear_m_per_s()).head<3>(),
      Vector6::Constant(c.derivative().kick_threshold_angular_rad_per_s()).head<3>();
  s.estimator_enabled = c.estimator().enabled();
  s.estimator.delay_steps = static_cast<int>(c.estimator().delay_steps());
  s.estimator.period_s = s.period_s;
  s.estimator.velocity_filter_gain = c.estimator().velocity_filter_gain();
  const Eigen::Vector3d inertia =
      mf::geometry::box_inertia(mover.mass_kg(), mover.size_x_m(), mover.size_y_m(), mover.size_z_m());
  s.estimator.inertia << mover.mass_kg(), mover.mass_kg(), mover.mass_kg(), inertia;
  s.allocation.current_limit_a = c.allocation().current_limit_a();
  s.allocation.max_saturated_coils = static_cast<int>(c.allocation().max_saturated_coils());
  s.activation_square_m = c.allocation().activation_square_m();
  s.max_active_coils = static_cast<int>(c.allocation().max_active_coils());
  const auto& safety = c.safety();
  // (1) counts sensor frames: with 500 Hz lasers, 5 frames are 10 controller cycles.
  s.safety.stale_cycles = static_cast<int>(
      std::lround(safety.stale_frames() * c.derivative().measurement_period_s() / s.period_s));
  s.safety.max_xy_error_m = safety.max_xy_error_m();
  s.safety.max_yaw_error_rad = safety.max_yaw_error_rad();
  s.safety.max_coils_out_of_range = static_cast<int>(safety.max_coils_out_of_range());
  s.safety.model_cz_min_m = safety.model_cz_min_m();
  s.safety.model_cz_max_m = safety.model_cz_max_m();
  s.safety.max_ramp_lag_m = safety.max_ramp_lag_m();
  s.safety.section_silent_cycles = static_cast<int>(std::lround(safety.section_report_timeout_s() / s.period_s));
  s.coil_resistance_ohm = inst.stator().coil().resistance_ohm();
  s.travel_limit_x_m = inst.stator().travel_limit_x_m();
  s.travel_limit_y_m = inst.stator().travel_limit_y_m();
  s.gain_change_min_factor = c.gain_change_min_factor();
  s.gain_change_max_factor = c.gain_change_max_factor();
  return s;
}

LiftCheckSettings lift_check_settings(const mf::config::Installation& inst, int mover_index) {
  LiftCheckSettings s;
  s.weight_n = inst.movers(mover_index).mass_kg() * 9.81;
  s.coil_resistance_ohm = inst.stator().coil().resistance_ohm();
  for (const auto& ps : inst.stator().power_supplies()) s.supplies[static_cast<int>(ps.id())] = {ps.voltage_v(), ps.current_limit_a()};
  for (const auto& sec : inst.stator().sections())
    s.supply_of_section[static_cast<int>(sec.id())] = static_cast<int>(sec.power_supply());
  return s;
}

}  // namespace mf::control
