#include "common/planner/angular_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mf::planner {

AngularProfile::AngularProfile(double omega_max, double alpha, double total)
    : omega_(omega_max), alpha_(alpha), total_(total) {
  if (!(omega_max > 0) || !(alpha > 0) || !(total > 0))
    throw std::invalid_argument("an angular profile needs a positive rate, acceleration and angle");
  if (omega_ * omega_ / alpha_ > total_) omega_ = std::sqrt(alpha_ * total_);  // too short for omega_max
  t_accel_ = omega_ / alpha_;
  phi_accel_ = omega_ * omega_ / (2 * alpha_);              // eq. A.12
  t_constant_ = (total_ - 2 * phi_accel_) / omega_;         // eq. A.14 (total = 2 pi n)
}

double AngularProfile::angle(double t) const {
  if (t <= 0) return 0;
  if (t < t_accel_) return alpha_ * t * t / 2;              // eq. A.11
  const double t2 = t - t_accel_;
  if (t2 < t_constant_) return phi_accel_ + omega_ * t2;    // eq. A.13
  const double t3 = std::min(t2 - t_constant_, t_accel_);
  return total_ - phi_accel_ + omega_ * t3 - alpha_ * t3 * t3 / 2;  // eq. A.15
}

double AngularProfile::rate(double t) const {
  if (t <= 0) return 0;
  if (t < t_accel_) return alpha_ * t;
  const double t2 = t - t_accel_;
  if (t2 < t_constant_) return omega_;
  const double t3 = std::min(t2 - t_constant_, t_accel_);
  return omega_ - alpha_ * t3;
}

}  // namespace mf::planner
