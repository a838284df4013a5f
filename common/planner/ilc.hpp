#pragma once
// Iterative learning control (thesis §7.3, eq. 7.3): after a played trajectory, the feed-forward effort of each
// step t is corrected with the position error 7 steps ahead and the derivative error 11 steps ahead,
//   u_{i+1,t} = u_{i,t} + k_lp (r_{i,t} - x_{i,t+7}) + k_ld (rdot_{i,t} - xdot_{i,t+11}),
// then low-pass filtered in the frequency domain (every component above the cut-off set to zero, §7.3: 10 Hz on
// the MagFloor). The measurement derivative is taken as the controller takes it (§4.2): a difference over the step
// followed by the first-order low-pass of time constant T (eq. 4.2).
#include <vector>

#include "common/planner/trajectory.hpp"

namespace mf::planner {

struct IlcSettings {
  Vector6 kp = Vector6::Zero();    // Table 7.1, N/m and N*m/rad
  Vector6 kd = Vector6::Zero();    // N*s/m and N*m*s/rad
  int position_lead_steps = 7;
  int derivative_lead_steps = 11;
  double derivative_filter_s = 0.004;
  bool filter = true;
  double cutoff_hz = 10.0;
  double dwell_s = 1.0;  // at rest at the start before each learning run (the schema's planner.ilc.dwell_s)
};

struct IlcSummary {
  int run = 0;                                // which learning run, 1-based
  Vector6 mean_abs_error = Vector6::Zero();  // |r_t - x_{t+lead}| averaged over the trajectory
  Vector6 max_abs_error = Vector6::Zero();
};

// `measured` holds the pose measured at each step of the run (same length as the trajectory). Updates the
// trajectory's feed-forward in place and returns the run's error summary.
IlcSummary ilc_update(Trajectory& trajectory, const std::vector<Vector6>& measured, const IlcSettings& settings);

// Zeroes every frequency above `cutoff_hz` of a uniformly sampled signal (mirrored to avoid edge effects).
std::vector<double> fft_low_pass(const std::vector<double>& signal, double step_s, double cutoff_hz);

}  // namespace mf::planner
