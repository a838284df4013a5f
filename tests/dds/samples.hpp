#pragma once
// Distinctive values for every field that matters of each contract type, so a round trip that drops or
// mangles a field is seen.
#include "tests/dds/contract_types.hpp"

namespace mf::testing {

inline void fill(mf::msg::Stamp& s, int k) {
  s.measured_ns(1'700'000'000'000'000'000 + k);
  s.published_ns(1'700'000'000'000'000'123 + k);
}
inline void fill(mf::msg::Pose6& p, int k) {
  p.x_m(0.001 * k); p.y_m(-0.002 * k); p.z_m(0.006); p.alpha_rad(1e-4 * k); p.beta_rad(-2e-4); p.gamma_rad(12.5 + k);
}
inline void fill(mf::msg::Axis6& a, int k) {
  a.x(1.0 + k); a.y(-2.0); a.z(62.5); a.alpha(0.1); a.beta(-0.2); a.gamma(0.3 * k);
}

inline void fill(mf::msg::CameraFrame& s, int k) {
  s.mover_id(3); fill(s.stamp(), k); s.frame_number(4'000'000'000u + k); s.valid(true); fill(s.pose_in_global(), k);
}
inline void fill(mf::msg::LaserFrame& s, int k) {
  s.rig_id(1); s.mover_id(2); fill(s.stamp(), k); s.frame_number(77 + k);
  for (int i = 0; i < 8; ++i) { s.displacement_m()[i] = 1e-4 * (i + 1) * k; s.head_valid()[i] = (i % 3) != 0; }
}
inline void fill(mf::msg::MoverPose& s, int k) {
  s.mover_id(1); fill(s.stamp(), k); s.frame_number(k); s.source(mf::msg::POSE_SOURCE_LASER); s.valid(true);
  s.stale(true); fill(s.pose_in_global(), k);
}
inline void fill(mf::msg::SimTruth& s, int k) {
  s.mover_id(1); fill(s.stamp(), k); fill(s.pose_in_global(), k); fill(s.velocity_in_global(), k); s.resting(true);
}
inline void fill(mf::msg::Reference& s, int k) {
  s.mover_id(2); fill(s.stamp(), k); s.step(1ull << 40 | k); fill(s.position_in_global(), k);
  fill(s.velocity_in_global(), k); fill(s.feedforward_in_global(), k + 1); s.log_run(true); s.run_id(9);
}
inline void fill(mf::msg::PlannerState& s, int k) {
  s.mover_id(1); fill(s.stamp(), k); s.mode(mf::msg::PLANNER_PLAYING); s.run_id(12); s.log_run(true);
  s.iteration(3); s.iterations_total(10); s.last_mean_abs_error()[0] = 0.0021; s.last_mean_abs_error()[5] = 1e-4;
  s.detail("learning run 3 of 10");
}
inline void fill(mf::msg::CoilTargets& s, int k) {
  s.section_id(5); s.mover_id(0); fill(s.stamp(), k); s.cycle(k); s.enable(true); s.coil_count(96);
  for (int i = 0; i < 96; ++i) s.current_a()[i] = static_cast<float>(0.01 * i - 0.3 * k);
  s.current_a()[127] = 0.0f;
}
inline void fill(mf::msg::CoilFeedback& s, int k) {
  s.section_id(7); fill(s.stamp(), k); s.cycle(2 * k); s.applied_target_cycle(k); s.state(mf::msg::SECTION_FAILSAFE);
  s.coil_count(96); s.drive_count(48);
  for (int i = 0; i < 96; ++i) { s.measured_current_a()[i] = static_cast<float>(-0.02 * i); s.voltage_v()[i] = static_cast<float>(i); }
  for (int i = 0; i < 48; ++i) { s.drive_state()[i] = mf::msg::DRIVE_OPERATION_ENABLED; s.drive_fault_code()[i] = static_cast<uint16_t>(i); }
  s.drive_state()[47] = mf::msg::DRIVE_FAULT;
  s.supply_voltage_v(79.5f); s.supply_current_a(12.25f); s.clamped_targets(3); s.rejected_targets(1);
}
inline void fill(mf::msg::ControllerStatus& s, int k) {
  s.mover_id(0); fill(s.stamp(), k); s.cycle(k); s.state(mf::msg::CONTROLLER_SHUT_OFF);
  s.shutoff_reason(mf::msg::SHUTOFF_SECTION_FAULT); s.shutoff_section(4); fill(s.error_in_global(), k);
  fill(s.effort_p_in_global(), k); fill(s.effort_i_in_global(), k + 1); fill(s.effort_d_in_global(), k + 2);
  fill(s.effort_ff_in_global(), k + 3); fill(s.wrench_in_mover(), k + 4); s.max_abs_current_a(8.5f);
  s.active_coils(36); s.saturated_coils(3); s.coil_power_w(250.5f); s.cycle_time_ns(12345); s.overruns(2);
  s.estimator_enabled(true);
}
inline void fill(mf::msg::ControllerState& s, int k) {
  s.mover_id(6); fill(s.stamp(), k); s.state(mf::msg::CONTROLLER_SHUT_OFF); s.shutoff_reason(mf::msg::SHUTOFF_SECTION_FAULT);
  s.shutoff_section(static_cast<int16_t>(k)); s.levitating(false);
}
inline void fill(mf::msg::Command& s, int k) {
  s.request_id(1000 + k); s.sender("test/0"); s.target_service("controller"); s.mover_id(0); s.section_id(-1);
  s.kind(mf::msg::CMD_GOAL); s.values()[0] = 0.01; s.values()[5] = 3.14; s.axis_mask()[0] = true;
  s.text("goal x=10mm"); fill(s.stamp(), k);
}
inline void fill(mf::msg::CommandReply& s, int k) {
  s.request_id(1000 + k); s.sender("test/0"); s.responder("controller/0"); s.accepted(false);
  s.message("goal x = 400 mm puts the mover's edge past the stator's edge"); fill(s.stamp(), k);
}
inline void fill(mf::msg::ConfigUpdate& s, int k) {
  s.request_id(k); s.sender("hmi"); s.target_service("controller"); s.mover_id(0);
  s.parameter("controller.gains.kp.x"); s.value(9500.0); fill(s.stamp(), k);
}
inline void fill(mf::msg::Event& s, int k) {
  fill(s.stamp(), k); s.source("amplifier/3"); s.severity(mf::msg::SEVERITY_SHUTOFF); s.kind(mf::msg::EVENT_FAILSAFE);
  s.mover_id(-1); s.section_id(3); s.topic("mf/coil_targets"); s.count(k); s.text("section 3 to 0 A: deadline");
}
inline void fill(mf::msg::ServiceState& s, int k) {
  s.instance("amplifier/3"); s.service("amplifier"); s.state(mf::msg::LIFECYCLE_ACTIVE); s.installation("magfloor-camera");
  s.host("rack3"); s.pid(4242 + k); fill(s.stamp(), k); s.detail("96 coils, 48 drives");
}
inline void fill(mf::msg::LoopReport& s, int k) {
  s.instance("controller/0"); s.loop("cycle"); fill(s.stamp(), k); s.period_s(0.001); s.cycles(1000 + k); s.overruns(2);
  s.lateness_p50_us(42.f); s.lateness_p99_us(180.f); s.lateness_max_us(2500.f); s.window_p50_us(40.f);
  s.window_p99_us(170.f); s.longest_input_gap_ms(3.f); s.lateness_max_at_ns(1'700'000'000'000'000'000 + k);
  s.longest_input_gap_at_ns(1'700'000'000'000'000'777 + k); s.rss_kb(30000 + k);
  s.window_longest_input_gap_ms(2.5f); s.window_longest_input_gap_at_ns(1'700'000'000'000'000'555 + k);
}
inline void fill(mf::msg::InstallationInfo& s, int k) {
  s.name("magfloor-camera"); s.description("768 coils"); s.domain_id(7); s.section_count(8); s.coil_count(768);
  s.mover_count(1); s.mover_ids()[0] = 0; s.mover_ids()[15] = 15; fill(s.stamp(), k);
}

}  // namespace mf::testing
