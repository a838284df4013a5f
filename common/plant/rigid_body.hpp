#pragma once
// The mover as a 6-DOF rigid body (thesis §2.2 frames). Inside, the orientation is a unit quaternion (mover to
// global) and the angular velocity is in mover axes, so nothing degenerates over unlimited yaw; outside, the pose
// is the mover frame's origin (bottom centre of the magnets) and XYZ Euler angles as everywhere else.
// Integrator: classical fourth-order Runge-Kutta at a fixed step (10 kHz by default), quaternion renormalised
// after each step. Euler's equations for the rotation: I w' + w x (I w) = torque.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mf::plant {

struct BodyParams {
  double mass_kg = 6.6;
  Eigen::Vector3d inertia_kg_m2 = Eigen::Vector3d(0.063, 0.063, 0.125);  // principal, mover axes
  Eigen::Vector3d com_in_mover_m = Eigen::Vector3d(0, 0, 0.006);
  double gravity_m_per_s2 = 9.81;
};

struct BodyState {
  Eigen::Vector3d com_in_global_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_in_global_m_per_s = Eigen::Vector3d::Zero();  // of the centre of mass
  Eigen::Quaterniond mover_to_global = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_in_mover_rad_per_s = Eigen::Vector3d::Zero();
};

// Force (N) and torque about the centre of mass (N*m), both in global axes; gravity is added by the body.
struct BodyWrench {
  Eigen::Vector3d force_in_global = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_in_global = Eigen::Vector3d::Zero();
};

class RigidBody {
 public:
  explicit RigidBody(const BodyParams& p = {}) : p_(p) {}
  const BodyParams& params() const { return p_; }
  BodyState& state() { return s_; }
  const BodyState& state() const { return s_; }

  // One RK4 step; `wrench(state)` is evaluated at each stage.
  template <class WrenchOf>
  void step(double dt, const WrenchOf& wrench) {
    const Derivative k1 = derivative(s_, wrench(s_));
    const BodyState s2 = advance(s_, k1, dt / 2);
    const Derivative k2 = derivative(s2, wrench(s2));
    const BodyState s3 = advance(s_, k2, dt / 2);
    const Derivative k3 = derivative(s3, wrench(s3));
    const BodyState s4 = advance(s_, k3, dt);
    const Derivative k4 = derivative(s4, wrench(s4));
    Derivative sum;
    sum.p = (k1.p + 2 * k2.p + 2 * k3.p + k4.p) / 6;
    sum.v = (k1.v + 2 * k2.v + 2 * k3.v + k4.v) / 6;
    sum.q = (k1.q + 2 * k2.q + 2 * k3.q + k4.q) / 6;
    sum.w = (k1.w + 2 * k2.w + 2 * k3.w + k4.w) / 6;
    s_ = advance(s_, sum, dt);
  }

  // The mover frame's origin and the XYZ Euler angles (gamma wrapped), from the state.
  Eigen::Vector3d origin_in_global() const { return origin_of(s_); }
  Eigen::Vector3d origin_of(const BodyState& s) const {
    return s.com_in_global_m - s.mover_to_global.toRotationMatrix() * p_.com_in_mover_m;
  }
  // Places the body with its mover-frame origin at `origin` and orientation R, at rest.
  void place(const Eigen::Vector3d& origin, const Eigen::Matrix3d& r_mover_to_global);
  // Kinetic plus gravitational potential energy (J), for the conservation test.
  double energy() const;
  // Velocity of a point fixed to the mover (given in mover coordinates), in global axes.
  Eigen::Vector3d point_velocity(const BodyState& s, const Eigen::Vector3d& point_in_mover) const;

 private:
  struct Derivative {
    Eigen::Vector3d p, v;
    Eigen::Vector4d q;  // w x y z
    Eigen::Vector3d w;
  };
  Derivative derivative(const BodyState& s, const BodyWrench& f) const;
  static BodyState advance(const BodyState& s, const Derivative& d, double dt);
  BodyParams p_;
  BodyState s_;
};

// XYZ Euler angle rates from the angular velocity (Euler rates are what mf/sim/truth carries).
Eigen::Vector3d euler_rates(const Eigen::Vector3d& euler_xyz_rad, const Eigen::Vector3d& omega_in_global);

}  // namespace mf::plant
