#pragma once
// The derivative of Algorithm 4.1 (thesis §4.2), for all six axes: reference and measurement differentiated
// separately, the measurement over the sensor frames actually elapsed (held when no new frame came, §4.2.3), the
// reference's change ignored on a step (§4.2.1), then the first-order low-pass of eq. 4.2-4.4.
#include "common/control/types.hpp"

namespace mf::control {

struct DerivativeSettings {
  double controller_period_s = 0.001;   // Ts of the reference derivative and of the filter
  double measurement_period_s = 0.001;  // Ts per sensor frame: 1 ms cameras, 2 ms lasers (§4.2.3)
  double filter_time_constant_s = 0.002;  // T of eq. 4.2: 2 ms prototype, 4 ms MagFloor
  Vector6 kick_threshold = Vector6::Constant(1.0);  // e_thresh per axis, m/s and rad/s
};

struct DerivativeOutput {
  Vector6 reference_rate = Vector6::Zero();    // r-dot
  Vector6 measurement_rate = Vector6::Zero();  // x-dot, held between frames
  Vector6 error_rate = Vector6::Zero();        // e-dot after step-kick removal, before the filter
  Vector6 filtered = Vector6::Zero();          // e-dot_f, what k_d multiplies
  bool kick = false;         // a step was detected in some axis this cycle
};

class Derivative {
 public:
  void configure(const DerivativeSettings& s);
  void reset();
  // One controller cycle. `frame` is the sensor's frame counter of `measured`.
  const DerivativeOutput& update(const Vector6& reference, const Vector6& measured, uint32_t frame);
  // The measurement derivative alone (lines 3-7), for the state estimator which filters it its own way.
  const Vector6& measurement_rate() const { return out_.measurement_rate; }
  // Lines 8-11 for an error rate formed elsewhere (the estimator's r-dot - v): the step-kick rule alone.
  static Vector6 remove_kick(const Vector6& error_rate, const Vector6& measurement_rate, const Vector6& threshold,
                             bool* kicked);

 private:
  DerivativeSettings s_;
  double filter_a_ = 0.5;  // 1 - Ts/T
  bool started_ = false;
  Vector6 r_prev_, x_prev_;
  uint32_t f_prev_ = 0;
  DerivativeOutput out_;
};

}  // namespace mf::control
