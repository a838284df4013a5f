#include "common/plant/plant.hpp"

#include <cmath>
#include <stdexcept>

#include "common/geometry/euler.hpp"
#include "common/magnetics/wrench_matrix.hpp"

namespace mf::plant {

Plant::Plant(const PlantSettings& s, PlantParts parts)
    : s_(s), parts_(std::move(parts)), body_(s.body), contact_(s.contact, s.size_x_m, s.size_y_m, s.bottom_sheet_m) {
  if (!parts_.table) throw std::invalid_argument("the plant needs the ground-truth wrench table");
  if (s_.eddy_damping_enabled && !parts_.damping) throw std::invalid_argument("eddy damping is on but has no model");
  current_a_.assign(parts_.true_coil_positions.size(), 0.0);
  energised_.reserve(parts_.true_coil_positions.size());
  for (size_t k = 0; k < parts_.section_ids.size(); ++k) {
    const int id = parts_.section_ids[k];
    if (id >= static_cast<int>(section_first_.size())) section_first_.resize(id + 1, -1);
    if (section_first_[id] < 0) section_first_[id] = static_cast<int>(k);
  }
}

void Plant::place(const Vector6& pose) {
  body_.place(pose.head<3>(), mf::geometry::rotation_xyz(pose[3], pose[4], pose[5]));
  yaw_.reset();
  update_truth(false);
}

void Plant::place_resting(double x, double y, double yaw) {
  // The nine contact springs' static sink under the weight, so that it starts at rest, not bouncing.
  const double sink = s_.body.mass_kg * s_.body.gravity_m_per_s2 / (9 * s_.contact.stiffness_n_per_m);
  Vector6 pose;
  pose << x, y, parts_.surface.cover_top_at(x, y) + s_.bottom_sheet_m - sink, 0, 0, yaw;
  place(pose);
  truth_.resting = true;
}

void Plant::set_section_currents(int section_id, const float* current, int count) {
  if (section_id < 0 || section_id >= static_cast<int>(section_first_.size()) || section_first_[section_id] < 0) return;
  const int first = section_first_[section_id];
  for (int i = 0; i < count; ++i) {
    const int k = first + i;
    if (k >= coil_count() || parts_.section_ids[k] != section_id) break;
    const double a = std::isfinite(current[i]) ? current[i] : 0.0;
    if (a != current_a_[k]) energised_dirty_ = true;
    current_a_[k] = a;
  }
}

void Plant::set_coil_current(int coil, double a) {
  if (coil < 0 || coil >= coil_count()) return;
  current_a_[coil] = std::isfinite(a) ? a : 0.0;
  energised_dirty_ = true;
}

void Plant::push(const Vector6& dv) {
  BodyState& st = body_.state();
  st.velocity_in_global_m_per_s += dv.head<3>();
  st.omega_in_mover_rad_per_s += st.mover_to_global.conjugate() * Eigen::Vector3d(dv.tail<3>());
}

Vector6 Plant::magnetic_wrench_in_mover() const {
  const BodyState& st = body_.state();
  const Eigen::Matrix3d r = st.mover_to_global.toRotationMatrix();
  const Eigen::Vector3d origin = body_.origin_of(st);
  const double gamma = mf::geometry::euler_xyz(r).z();
  Vector6 w = Vector6::Zero();
  const double reach = parts_.table->spec().half_range_xy_m * 1.5;  // past this a coil is off the array whatever the yaw
  for (int k : energised_) {
    const Eigen::Vector3d& c = parts_.true_coil_positions[k];
    if (std::abs(c.x() - origin.x()) > reach || std::abs(c.y() - origin.y()) > reach) continue;
    w += current_a_[k] * mf::magnetics::table_coil_wrench(*parts_.table, r, origin, gamma, c);
  }
  return w;
}

EddyDamping::Drag Plant::damping_coefficients(const BodyState& st) const {
  if (!s_.eddy_damping_enabled) return {};
  const Eigen::Matrix3d r = st.mover_to_global.toRotationMatrix();
  const Eigen::Vector3d origin = body_.origin_of(st);
  const double depth = origin.z() - parts_.surface.sheet_mid_at(origin.x(), origin.y());  // below the magnets
  // The sheet's depth under mover point (x, y): depth + R(2,0) x + R(2,1) y.
  return parts_.damping->coefficients(depth, r(2, 0), r(2, 1));
}

BodyWrench Plant::damping_wrench(const BodyState& st, const EddyDamping::Drag& d) const {
  BodyWrench w;
  if (!s_.eddy_damping_enabled) return w;
  const Eigen::Vector3d origin = body_.origin_of(st);
  const double sheet_z = parts_.surface.sheet_mid_at(origin.x(), origin.y());
  const Eigen::Vector3d v = body_.point_velocity(st, Eigen::Vector3d::Zero());
  const Eigen::Vector3d omega = st.mover_to_global * st.omega_in_mover_rad_per_s;
  const Eigen::Vector3d f(-d.cx * v.x(), -d.cy * v.y(), -d.cz * v.z());
  w.force_in_global = f;
  // The drag acts in the sheet, below the centre of mass, plus the rotational drags.
  const Eigen::Vector3d arm = Eigen::Vector3d(origin.x(), origin.y(), sheet_z) - st.com_in_global_m;
  w.torque_in_global = arm.cross(f) - Eigen::Vector3d(d.c_roll * omega.x(), d.c_pitch * omega.y(), d.c_yaw * omega.z());
  return w;
}

void Plant::step() {
  const bool currents_changed = energised_dirty_;
  if (energised_dirty_) {
    energised_.clear();
    for (int k = 0; k < coil_count(); ++k)
      if (current_a_[k] != 0) energised_.push_back(k);
    energised_dirty_ = false;
  }
  // The magnetic wrench is held over the step (the currents are, and the pose moves microns in 0.1 ms); contact
  // and drag are evaluated at every Runge-Kutta stage, as their stiffness needs. It is looked up again when the
  // currents changed or the mover has moved more than kWrenchReuse* since the last lookup: at the fieldbus's 2 kHz
  // at rest, every step at speed. 2 um (or 20 urad, 4 um at a coil 0.2 m out) changes it by about 0.01 N.
  const Eigen::Vector3d origin0 = body_.origin_of(body_.state());
  const bool moved = (origin0 - wrench_origin_).cwiseAbs().maxCoeff() > kWrenchReuseM ||
                     body_.state().mover_to_global.angularDistance(wrench_attitude_) > kWrenchReuseRad;
  if (currents_changed || moved || !wrench_valid_) {
    wrench_in_mover_ = magnetic_wrench_in_mover();
    wrench_origin_ = origin0;
    wrench_attitude_ = body_.state().mover_to_global;
    wrench_valid_ = true;
  }
  const Vector6& wm = wrench_in_mover_;
  const Eigen::Matrix3d r0 = body_.state().mover_to_global.toRotationMatrix();
  BodyWrench magnetic;
  magnetic.force_in_global = r0 * wm.head<3>();
  magnetic.torque_in_global = r0 * wm.tail<3>();
  bool touching = false;
  // Contact only where the sheet is within reach this step: the clearance now against twice the distance any point
  // of the mover (0.3 m out at most) can travel in it. Hovering 1.7 mm up, the springs are skipped.
  const BodyState& st0 = body_.state();
  const double reach = 2 * s_.step_s * (st0.velocity_in_global_m_per_s.norm() + 0.3 * st0.omega_in_mover_rad_per_s.norm());
  const bool contact = s_.contact_enabled && contact_.clearance(body_, st0, parts_.surface) < reach + 1e-5;
  drag_ = damping_coefficients(body_.state());  // gap and tilt change microns within a step: once per step
  body_.step(s_.step_s, [&](const BodyState& st) {
    BodyWrench w = magnetic;
    w.force_in_global += disturbance_.head<3>();
    w.torque_in_global += disturbance_.tail<3>();
    if (s_.eddy_damping_enabled) {
      const BodyWrench d = damping_wrench(st, drag_);
      w.force_in_global += d.force_in_global;
      w.torque_in_global += d.torque_in_global;
    }
    if (contact) touching |= contact_.add_wrench(body_, st, parts_.surface, w);
    return w;
  });
  if (contact) contact_.never_below(body_, parts_.surface);
  truth_.time_s += s_.step_s;
  truth_.magnetic_wrench_in_global << magnetic.force_in_global, magnetic.torque_in_global;
  update_truth(touching);
}

void Plant::update_truth(bool touching) {
  const BodyState& st = body_.state();
  const Eigen::Matrix3d r = st.mover_to_global.toRotationMatrix();
  const Eigen::Vector3d e = mf::geometry::euler_xyz(r);
  truth_.pose.head<3>() = body_.origin_of(st);
  truth_.pose[3] = e.x();
  truth_.pose[4] = e.y();
  truth_.pose[5] = yaw_.update(e.z());
  truth_.velocity.head<3>() = body_.point_velocity(st, Eigen::Vector3d::Zero());
  truth_.velocity.tail<3>() = euler_rates(e, st.mover_to_global * st.omega_in_mover_rad_per_s);
  truth_.clearance_m = contact_.clearance(body_, st, parts_.surface);
  // On the sheet: touching it, or within 20 um of it (a point settling on the uneven true surface bounces microns).
  truth_.resting = touching || truth_.clearance_m < 2e-5;
  if (s_.eddy_damping_enabled) {
    const BodyWrench d = damping_wrench(st, drag_);
    truth_.damping_wrench_in_global << d.force_in_global, d.torque_in_global;
  }
}

}  // namespace mf::plant
