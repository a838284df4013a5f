#include "common/plant/rigid_body.hpp"

namespace mf::plant {

RigidBody::Derivative RigidBody::derivative(const BodyState& s, const BodyWrench& f) const {
  Derivative d;
  d.p = s.velocity_in_global_m_per_s;
  d.v = f.force_in_global / p_.mass_kg + Eigen::Vector3d(0, 0, -p_.gravity_m_per_s2);
  const Eigen::Quaterniond& q = s.mover_to_global;
  const Eigen::Vector3d& w = s.omega_in_mover_rad_per_s;
  // q' = 1/2 q (0, w) with w in body axes.
  const Eigen::Quaterniond qd = q * Eigen::Quaterniond(0, w.x(), w.y(), w.z());
  d.q = 0.5 * Eigen::Vector4d(qd.w(), qd.x(), qd.y(), qd.z());
  const Eigen::Vector3d torque_in_mover = q.conjugate() * f.torque_in_global;
  const Eigen::Vector3d& inertia = p_.inertia_kg_m2;
  d.w = (torque_in_mover - w.cross(inertia.cwiseProduct(w))).cwiseQuotient(inertia);
  return d;
}

BodyState RigidBody::advance(const BodyState& s, const Derivative& d, double dt) {
  BodyState out;
  out.com_in_global_m = s.com_in_global_m + d.p * dt;
  out.velocity_in_global_m_per_s = s.velocity_in_global_m_per_s + d.v * dt;
  const Eigen::Quaterniond& q = s.mover_to_global;
  Eigen::Quaterniond qn(q.w() + d.q[0] * dt, q.x() + d.q[1] * dt, q.y() + d.q[2] * dt, q.z() + d.q[3] * dt);
  qn.normalize();
  out.mover_to_global = qn;
  out.omega_in_mover_rad_per_s = s.omega_in_mover_rad_per_s + d.w * dt;
  return out;
}

void RigidBody::place(const Eigen::Vector3d& origin, const Eigen::Matrix3d& r) {
  s_ = BodyState{};
  s_.mover_to_global = Eigen::Quaterniond(r).normalized();
  s_.com_in_global_m = origin + r * p_.com_in_mover_m;
}

double RigidBody::energy() const {
  const Eigen::Vector3d& w = s_.omega_in_mover_rad_per_s;
  return 0.5 * p_.mass_kg * s_.velocity_in_global_m_per_s.squaredNorm() +
         0.5 * w.dot(p_.inertia_kg_m2.cwiseProduct(w)) + p_.mass_kg * p_.gravity_m_per_s2 * s_.com_in_global_m.z();
}

Eigen::Vector3d RigidBody::point_velocity(const BodyState& s, const Eigen::Vector3d& point_in_mover) const {
  const Eigen::Vector3d arm = s.mover_to_global * (point_in_mover - p_.com_in_mover_m);
  return s.velocity_in_global_m_per_s + (s.mover_to_global * s.omega_in_mover_rad_per_s).cross(arm);
}

Eigen::Vector3d euler_rates(const Eigen::Vector3d& e, const Eigen::Vector3d& omega_in_global) {
  // R = Rx(a) Ry(b) Rz(g): omega = a' x + b' Rx y + g' Rx Ry z.
  const Eigen::Matrix3d rx = Eigen::AngleAxisd(e.x(), Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d ry = Eigen::AngleAxisd(e.y(), Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Matrix3d m;
  m.col(0) = Eigen::Vector3d::UnitX();
  m.col(1) = rx * Eigen::Vector3d::UnitY();
  m.col(2) = rx * ry * Eigen::Vector3d::UnitZ();
  return m.partialPivLu().solve(omega_in_global);
}

}  // namespace mf::plant
