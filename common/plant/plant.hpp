#pragma once
// The levitated mover over the stator, stepped in lockstep with simulated time (issue 4): the rigid body, the
// ground-truth magnetics (the wrench table, with the coils where they truly are, §4.4.2), gravity, the cover sheet's
// contact and eddy-current drag, and the disturbances a test injects. Currents come from the amplifiers' reports;
// the plant never sees what the controller asked for. Deterministic: no clock, no randomness inside a step.
#include <vector>

#include "common/geometry/yaw_unwrap.hpp"
#include "common/magnetics/wrench_table.hpp"
#include "common/plant/contact.hpp"
#include "common/plant/eddy_damping.hpp"
#include "common/plant/rigid_body.hpp"
#include "common/plant/stator_surface.hpp"

namespace mf::plant {

using Vector6 = Eigen::Matrix<double, 6, 1>;

struct PlantSettings {
  double step_s = 1e-4;
  BodyParams body;
  double size_x_m = 0.337, size_y_m = 0.337;
  double bottom_sheet_m = 0.001;   // below the magnets (§6.4)
  ContactParams contact;
  bool contact_enabled = true;
  bool eddy_damping_enabled = true;
};

struct Truth {
  double time_s = 0;
  Vector6 pose = Vector6::Zero();      // mover origin in global, XYZ Euler, gamma unwrapped
  Vector6 velocity = Vector6::Zero();  // m/s and Euler rates
  bool resting = false;                // touching the cover sheet
  double clearance_m = 0;              // lowest point of the mover above the cover sheet
  Vector6 magnetic_wrench_in_global = Vector6::Zero();
  Vector6 damping_wrench_in_global = Vector6::Zero();
};

struct PlantParts {
  const mf::magnetics::WrenchTable* table = nullptr;
  const EddyDamping* damping = nullptr;     // may be null when damping is off
  std::vector<Eigen::Vector3d> true_coil_positions;  // in CoilMap order
  std::vector<int> section_ids;            // per coil
  std::vector<int> coil_index;             // per coil, within its section
  StatorSurface surface;
};

class Plant {
 public:
  Plant(const PlantSettings& s, PlantParts parts);

  // Places the mover resting-free at a pose (origin, XYZ Euler), at rest.
  void place(const Vector6& pose);
  // Places it on the cover sheet at (x, y, yaw): the bottom sheet touching.
  void place_resting(double x_m, double y_m, double yaw_rad);
  // A section's measured currents (section-local index), as on mf/coil_feedback.
  void set_section_currents(int section_id, const float* current_a, int count);
  void set_coil_current(int coil, double current_a);
  // A steady force and torque in global axes (at the centre of mass), until changed.
  void set_disturbance(const Vector6& wrench_in_global) { disturbance_ = wrench_in_global; }
  // A push: an instant change of velocity (m/s, rad/s about global axes).
  void push(const Vector6& velocity_change);

  void step();
  const Truth& truth() const { return truth_; }
  const RigidBody& body() const { return body_; }
  RigidBody& body() { return body_; }
  const PlantSettings& settings() const { return s_; }
  double coil_current_a(int coil) const { return current_a_[coil]; }
  int coil_count() const { return static_cast<int>(parts_.true_coil_positions.size()); }
  const PlantParts& parts() const { return parts_; }
  // The ground-truth wrench (mover axes, about the centre of mass) of the present currents at the present pose.
  Vector6 magnetic_wrench_in_mover() const;
  // The damping drag (global) the present motion meets.
  BodyWrench damping_wrench(const BodyState& s) const { return damping_wrench(s, damping_coefficients(s)); }

 private:
  void update_truth(bool touching);
  EddyDamping::Drag damping_coefficients(const BodyState& s) const;
  BodyWrench damping_wrench(const BodyState& s, const EddyDamping::Drag& d) const;
  PlantSettings s_;
  PlantParts parts_;
  RigidBody body_;
  Contact contact_;
  std::vector<double> current_a_;
  std::vector<int> energised_;
  std::vector<int> section_first_;  // by section id: index of its first coil
  bool energised_dirty_ = true;
  Vector6 disturbance_ = Vector6::Zero();
  mf::geometry::YawUnwrap yaw_;
  EddyDamping::Drag drag_;  // this step's coefficients
  static constexpr double kWrenchReuseM = 2e-6, kWrenchReuseRad = 2e-5;
  Vector6 wrench_in_mover_ = Vector6::Zero();  // the last lookup, and where the mover was for it
  Eigen::Vector3d wrench_origin_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond wrench_attitude_ = Eigen::Quaterniond::Identity();
  bool wrench_valid_ = false;
  Truth truth_;
};

}  // namespace mf::plant
