#pragma once
// The thesis's figures of merit, computed from a 1 kHz record (ch. 6-7): step responses (§6.3), latency by the
// §6.2 method, tracking errors over the constant-speed part or a middle loop (§6.4), fluctuation bands, and the
// standard deviation of the levitation error (Table 6.1).
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

#include "common/harness/closed_loop.hpp"

namespace mf::experiment {

using Samples = mf::harness::Samples;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One axis of one sample: e.g. the measured x.
using Signal = std::function<double(const mf::harness::Sample&)>;
Signal measured(int axis);
Signal truth(int axis);
Signal reference(int axis);      // the planner's
Signal reference_used(int axis); // the controller's (z with the coil height)

struct StepResponse {
  double rise_time_s = kNaN;      // 10 % to 90 % of the step
  double settling_time_s = kNaN;  // from the step until it stays within 2 % of it; NaN if it never does
  double overshoot_pct = kNaN;    // beyond the target, % of the step
};

// The step from y0 to y1 commanded at samples[first]; looks at samples [first, last).
StepResponse step_response(const Samples& s, size_t first, size_t last, const Signal& y, double y0, double y1);

// §6.2: the time from the step command until the measurement has moved 1/80 of the step, less the time a mass m
// under the constant effort kp * step would take to move it (eq. 6.1-6.2): sqrt(2 d m / (kp step)).
double latency_s(const Samples& s, size_t first, size_t last, const Signal& y, double y0, double step, double kp,
                 double mass_kg);
double latency_theory_s(double kp, double mass_kg);

// Mean |a - b| over the samples [first, last) that pass `keep`; b may be taken `lag` samples earlier (§7.2: with
// the estimator the measurement is compared with the reference of 7 ms before).
double mean_abs(const Samples& s, size_t first, size_t last, const Signal& a, const Signal& b, int lag = 0,
                const std::function<bool(size_t)>& keep = {});
// Mean of the x-y distance between measured and reference.
double mean_abs_xy(const Samples& s, size_t first, size_t last, int lag = 0, const std::function<bool(size_t)>& keep = {});

struct Band {
  double min = kNaN, max = kNaN;
};
Band band(const Samples& s, size_t first, size_t last, const Signal& y);
// The largest deviation of y from its value at samples[from], over [from, last).
double max_deviation(const Samples& s, size_t from, size_t last, const Signal& y);
double standard_deviation(const Samples& s, size_t first, size_t last, const Signal& a, const Signal& b);

// Indices where the reference moves at a constant speed: |v_ref| within 1 % of the speed and above 1e-6.
std::function<bool(size_t)> at_constant_speed(const Samples& s, double speed, bool rotation = false);

// §6.4's "overshoot at the ends of the ramp": wherever the x-y reference comes to rest after moving, how far the
// measurement runs past the end point along the direction of motion within the next 0.5 s (the largest, m).
double ramp_end_overshoot(const Samples& s, size_t first, size_t last);
// The levitation gap: measured z less the coil height the controller added to the reference (§4.4.2).
Signal measured_gap();
// The error of one axis against the controller's reference.
Signal error(int axis);

}  // namespace mf::experiment
