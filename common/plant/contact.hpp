#pragma once
// The mover resting on, lifting off and landing on the cover sheet: the bottom of the mover (its 1 mm aluminium
// sheet under the magnets, §6.4) touches the sheet at nine points (corners, edge middles, centre). Each is a stiff
// spring-damper that only pushes, with regularised Coulomb friction against sliding. Stiff enough that the
// mover sinks microns, not millimetres; `never_below()` then keeps every point out of the stator outright.
#include <array>

#include "common/plant/rigid_body.hpp"
#include "common/plant/stator_surface.hpp"

namespace mf::plant {

struct ContactParams {
  double stiffness_n_per_m = 2e6;   // per point
  double damping_n_s_per_m = 2e3;   // per point
  double friction_coefficient = 0.3;
  double slip_speed_m_per_s = 1e-3;  // below this friction grows linearly with the slip speed
};

class Contact {
 public:
  Contact() = default;
  Contact(const ContactParams& p, double size_x_m, double size_y_m, double bottom_below_origin_m);
  // Adds the contact forces and their torques about the centre of mass for state `s`; true if any point touches.
  bool add_wrench(const RigidBody& body, const BodyState& s, const StatorSurface& surface, BodyWrench& w) const;
  // After a step: a point found below the sheet is lifted to it (and its downward speed removed).
  void never_below(RigidBody& body, const StatorSurface& surface) const;
  // The lowest contact point's height above the cover sheet (m); negative when pressed in.
  double clearance(const RigidBody& body, const BodyState& s, const StatorSurface& surface) const;
  const ContactParams& params() const { return p_; }

 private:
  ContactParams p_;
  std::array<Eigen::Vector3d, 9> points_in_mover_{};
};

}  // namespace mf::plant
