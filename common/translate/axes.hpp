#pragma once
// The six-axis IDL types (mf::msg::Pose6: m and rad; mf::msg::Axis6: rates or efforts) <-> Eigen 6-vectors in the
// order x, y, z, alpha, beta, gamma. One place for every translator.
#include <Eigen/Core>

#include "common.h"

namespace mf::translate {

using Vector6 = Eigen::Matrix<double, 6, 1>;

inline Vector6 pose6(const mf::msg::Pose6& m) {
  Vector6 v;
  v << m.x_m(), m.y_m(), m.z_m(), m.alpha_rad(), m.beta_rad(), m.gamma_rad();
  return v;
}

inline void set_pose6(mf::msg::Pose6& m, const Vector6& v) {
  m.x_m(v[0]);
  m.y_m(v[1]);
  m.z_m(v[2]);
  m.alpha_rad(v[3]);
  m.beta_rad(v[4]);
  m.gamma_rad(v[5]);
}

inline Vector6 axis6(const mf::msg::Axis6& a) {
  Vector6 v;
  v << a.x(), a.y(), a.z(), a.alpha(), a.beta(), a.gamma();
  return v;
}

inline void set_axis6(mf::msg::Axis6& a, const Vector6& v) {
  a.x(v[0]);
  a.y(v[1]);
  a.z(v[2]);
  a.alpha(v[3]);
  a.beta(v[4]);
  a.gamma(v[5]);
}

}  // namespace mf::translate
