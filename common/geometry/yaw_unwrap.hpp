#pragma once
// Algorithm 4.2: the yaw angle extended to unlimited range. Vicon (and the laser solve) report gamma wrapped to
// (-pi, pi]; a jump of about a full turn between two frames is a wrap, not a motion.
#include <cmath>

namespace mf::geometry {

class YawUnwrap {
 public:
  // Returns the unwrapped yaw for a new wrapped (or partly unwrapped) measurement.
  double update(double yaw_rad) {
    if (!std::isfinite(yaw_rad)) return yaw_rad;
    if (!started_) {
      started_ = true;
      previous_ = yaw_rad;
      return yaw_rad;
    }
    const double revs = std::round((previous_ - yaw_rad) / (2 * M_PI));  // line 1
    const double unwrapped = yaw_rad + 2 * M_PI * revs;                 // line 2
    previous_ = unwrapped;                                              // line 3
    return unwrapped;
  }
  void reset() { started_ = false; }

 private:
  bool started_ = false;
  double previous_ = 0;
};

}  // namespace mf::geometry
