#include "common/control/derivative.hpp"

#include <algorithm>

namespace mf::control {

void Derivative::configure(const DerivativeSettings& s) {
  s_ = s;
  // eq. 4.2: G(z) = (Ts/T) z / (z - (1 - Ts/T)); a time constant below Ts would be no filter at all.
  filter_a_ = std::clamp(1.0 - s.controller_period_s / s.filter_time_constant_s, 0.0, 1.0);
  reset();
}

void Derivative::reset() {
  started_ = false;
  out_ = DerivativeOutput{};
  out_.reference_rate.setZero();
  out_.measurement_rate.setZero();
  out_.error_rate.setZero();
  out_.filtered.setZero();
}

Vector6 Derivative::remove_kick(const Vector6& e_dot, const Vector6& x_dot, const Vector6& threshold, bool* kicked) {
  Vector6 out = e_dot;
  for (int a = 0; a < kAxes; ++a) {
    if (std::abs(e_dot[a]) > std::abs(x_dot[a]) && std::abs(e_dot[a]) >= threshold[a]) {  // line 9: a step input
      out[a] = -x_dot[a];                                                                   // line 10
      if (kicked) *kicked = true;
    }
  }
  return out;
}

const DerivativeOutput& Derivative::update(const Vector6& r, const Vector6& x, uint32_t frame) {
  if (!started_) {
    started_ = true;
    r_prev_ = r;
    x_prev_ = x;
    f_prev_ = frame;
  }
  out_.reference_rate = (r - r_prev_) / s_.controller_period_s;  // line 1
  r_prev_ = r;                                                     // line 2
  // Line 3: has the frame number moved on? Counted modulo 2^32 so a wrap is a step forward; a counter that went
  // backwards (a sensor restart) re-bases without a derivative.
  const int32_t frames = static_cast<int32_t>(frame - f_prev_);
  if (frames > 0) {
    out_.measurement_rate = (x - x_prev_) / (frames * s_.measurement_period_s);  // line 4
    x_prev_ = x;                                                                   // lines 5-6
    f_prev_ = frame;
  } else if (frames < 0) {
    x_prev_ = x;
    f_prev_ = frame;
  }
  out_.error_rate = out_.reference_rate - out_.measurement_rate;  // line 8
  out_.kick = false;
  out_.error_rate = remove_kick(out_.error_rate, out_.measurement_rate, s_.kick_threshold, &out_.kick);  // lines 9-11
  out_.filtered = filter_a_ * out_.filtered + (1.0 - filter_a_) * out_.error_rate;                        // line 12, eq. 4.4
  return out_;
}

}  // namespace mf::control
