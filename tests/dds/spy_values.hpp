#pragma once
// The values the spy tests' peer writes, as functions of the sample number, so that a test can check that what
// the spy printed or the recorder wrote is exactly what was written.
#include <cmath>
#include <cstdint>

#include "pose.h"

#if __has_include("probe.h")
#include "probe.h"
#endif

namespace mf::testing {

inline double pose_x_m(uint32_t i) { return 0.01 * std::sin(1e-3 * i) + 1e-9 / (i + 0.3); }
inline double pose_gamma_rad(uint32_t i) { return std::sqrt(2.0) * i * 1e-4; }

inline mf::msg::MoverPose pose_sample(uint32_t i, int64_t now_ns) {
  mf::msg::MoverPose p{};
  p.mover_id(0);
  p.frame_number(i);
  p.valid(true);
  p.stamp().measured_ns(now_ns);
  p.stamp().published_ns(now_ns);
  p.pose_in_global().x_m(pose_x_m(i));
  p.pose_in_global().y_m(-pose_x_m(i + 7));
  p.pose_in_global().z_m(0.006 + 1e-7 * (i % 13));
  p.pose_in_global().gamma_rad(pose_gamma_rad(i));
  return p;
}

inline double probe_added_m(uint32_t i) { return 1.0 / 3.0 + i * 1e-6; }

#if __has_include("probe.h")
inline mf::probe::FutureStatus probe_sample(uint32_t i) {
  mf::probe::FutureStatus s{};
  s.mover_id(7);
  s.measured_ns(static_cast<int64_t>(i) * 1000);
  s.gain_x().axis("x");
  s.gain_x().kp(350.5);
  s.gain_z().axis("z");
  s.gain_z().kp(1.0 / 7.0);
  s.added_field_m(probe_added_m(i));
  s.samples()[0] = 0.1f;
  s.samples()[1] = static_cast<float>(i);
  s.samples()[2] = -2.5f;
  s.ok(i % 2 == 0);
  return s;
}
#endif

}  // namespace mf::testing
