#include "common/plant/contact.hpp"

#include <algorithm>
#include <cmath>

namespace mf::plant {

Contact::Contact(const ContactParams& p, double sx, double sy, double bottom) : p_(p) {
  int k = 0;
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i) points_in_mover_[k++] = Eigen::Vector3d(0.5 * sx * i, 0.5 * sy * j, -bottom);
}

bool Contact::add_wrench(const RigidBody& body, const BodyState& s, const StatorSurface& surface, BodyWrench& w) const {
  const Eigen::Matrix3d r = s.mover_to_global.toRotationMatrix();
  const Eigen::Vector3d origin = body.origin_of(s);
  bool touching = false;
  for (const auto& pm : points_in_mover_) {
    const Eigen::Vector3d pg = origin + r * pm;
    const double depth = surface.cover_top_at(pg.x(), pg.y()) - pg.z();
    if (depth <= 0) continue;
    const Eigen::Vector3d v = body.point_velocity(s, pm);
    const double normal = std::max(0.0, p_.stiffness_n_per_m * depth - p_.damping_n_s_per_m * v.z());
    if (normal <= 0) continue;
    touching = true;
    Eigen::Vector3d f(0, 0, normal);
    const Eigen::Vector2d slip(v.x(), v.y());
    const double speed = slip.norm();
    if (speed > 0) {
      const double scale = p_.friction_coefficient * normal / std::max(speed, p_.slip_speed_m_per_s);
      f.x() -= scale * slip.x();
      f.y() -= scale * slip.y();
    }
    w.force_in_global += f;
    w.torque_in_global += (pg - s.com_in_global_m).cross(f);
  }
  return touching;
}

double Contact::clearance(const RigidBody& body, const BodyState& s, const StatorSurface& surface) const {
  const Eigen::Matrix3d r = s.mover_to_global.toRotationMatrix();
  const Eigen::Vector3d origin = body.origin_of(s);
  double lowest = 1e9;
  for (const auto& pm : points_in_mover_) {
    const Eigen::Vector3d pg = origin + r * pm;
    lowest = std::min(lowest, pg.z() - surface.cover_top_at(pg.x(), pg.y()));
  }
  return lowest;
}

void Contact::never_below(RigidBody& body, const StatorSurface& surface) const {
  // The springs allow microns of sinking; more than 0.1 mm would be passing through: lift the body out.
  constexpr double kMaxSink = 1e-4;
  const double c = clearance(body, body.state(), surface);
  if (c < -kMaxSink) {
    body.state().com_in_global_m.z() += -kMaxSink - c;
    body.state().velocity_in_global_m_per_s.z() = std::max(0.0, body.state().velocity_in_global_m_per_s.z());
  }
}

}  // namespace mf::plant
