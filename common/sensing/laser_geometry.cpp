#include "common/sensing/laser_geometry.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/geometry/euler.hpp"

namespace mf::sensing {
namespace {

Eigen::Vector3d vec(const mf::config::Vec3& v) { return {v.x_m(), v.y_m(), v.z_m()}; }

// The plate's plane in mover coordinates: a point on it and its normal (the mover's axis it faces).
void plate_plane(const LaserRig& rig, Plate p, Eigen::Vector3d& point, Eigen::Vector3d& normal) {
  switch (p) {
    case Plate::kTop: point = {0, 0, rig.top_height_m}; normal = Eigen::Vector3d::UnitZ(); break;
    case Plate::kMinusX: point = {-rig.half_width_m, 0, 0}; normal = Eigen::Vector3d::UnitX(); break;
    case Plate::kPlusY: point = {0, rig.half_width_m, 0}; normal = Eigen::Vector3d::UnitY(); break;
  }
}

bool on_plate(const LaserRig& rig, Plate p, const Eigen::Vector3d& hit_in_mover) {
  const double l = rig.plate_half_length_m;
  switch (p) {
    case Plate::kTop: return std::abs(hit_in_mover.x()) <= l && std::abs(hit_in_mover.y()) <= l;
    case Plate::kMinusX:
      return std::abs(hit_in_mover.y()) <= l && hit_in_mover.z() >= rig.side_plate_bottom_m && hit_in_mover.z() <= rig.top_height_m;
    case Plate::kPlusY:
      return std::abs(hit_in_mover.x()) <= l && hit_in_mover.z() >= rig.side_plate_bottom_m && hit_in_mover.z() <= rig.top_height_m;
  }
  return false;
}

}  // namespace

LaserRig laser_rig(const mf::config::LaserSystem& laser) {
  LaserRig rig;
  rig.half_width_m = laser.mover_half_width_m();
  rig.top_height_m = laser.mover_top_height_m();
  rig.frame_to_global = mf::geometry::rotation_xyz(laser.frame_alpha_rad(), laser.frame_beta_rad(), laser.frame_yaw_rad());
  rig.frame_in_global_m = vec(laser.frame_position_in_global());
  for (int k = 0; k < kLaserHeads; ++k) {
    const auto& h = laser.heads(k);
    LaserHead& head = rig.heads[k];
    head.emitter_in_frame_m = vec(h.position_in_frame());
    head.direction_in_frame = vec(h.direction_in_frame()).normalized();
    head.reference_m = h.reference_distance_m();
    head.range_m = h.range_m();
    head.noise_m = h.noise_m();
    // Which plate it looks at follows from its beam: down onto the top, +x onto the -x side, -y onto the +y side.
    const Eigen::Vector3d& d = head.direction_in_frame;
    if (d.z() < -0.9) head.plate = Plate::kTop;
    else if (d.x() > 0.9) head.plate = Plate::kMinusX;
    else if (d.y() < -0.9) head.plate = Plate::kPlusY;
    else
      throw std::invalid_argument("laser head " + std::to_string(k + 1) +
                                  ": its beam must point down (-z), along +x or along -y (Fig. 5.8)");
  }
  const auto at_reference = expected_readings(rig, PoseInFrame{});
  for (int k = 0; k < kLaserHeads; ++k)
    if (!at_reference[k].valid)
      throw std::invalid_argument("laser head " + std::to_string(k + 1) + " does not see its plate with the mover at the frame's origin");
  return rig;
}

std::array<HeadReading, kLaserHeads> expected_readings(const LaserRig& rig, const PoseInFrame& pose) {
  std::array<HeadReading, kLaserHeads> out{};
  for (int k = 0; k < kLaserHeads; ++k) {
    const LaserHead& h = rig.heads[k];
    Eigen::Vector3d point_m = Eigen::Vector3d::Zero(), normal_m = Eigen::Vector3d::Zero();
    plate_plane(rig, h.plate, point_m, normal_m);
    // Steps 1-3 of §5.4.1: the plate's plane moved by the pose; step 4: where the beam meets it.
    const Eigen::Vector3d n = pose.mover_to_frame * normal_m;
    const Eigen::Vector3d p0 = pose.position_m + pose.mover_to_frame * point_m;
    const double along = n.dot(h.direction_in_frame);
    if (std::abs(along) < 1e-9) continue;
    const double distance = n.dot(p0 - h.emitter_in_frame_m) / along;
    const Eigen::Vector3d hit = h.emitter_in_frame_m + distance * h.direction_in_frame;
    const Eigen::Vector3d hit_in_mover = pose.mover_to_frame.transpose() * (hit - pose.position_m);
    // Step 5: the reading, positive when the plate is closer than the reference distance.
    out[k].displacement_m = h.reference_m - distance;
    out[k].valid = distance > 0 && std::abs(out[k].displacement_m) <= h.range_m && on_plate(rig, h.plate, hit_in_mover);
  }
  return out;
}

PoseInFrame to_frame(const LaserRig& rig, const Eigen::Vector3d& m_g, const Eigen::Matrix3d& r_mg) {
  PoseInFrame f;
  f.mover_to_frame = rig.frame_to_global.transpose() * r_mg;
  f.position_m = rig.frame_to_global.transpose() * (m_g - rig.frame_in_global_m);
  return f;
}

void to_global(const LaserRig& rig, const PoseInFrame& f, Eigen::Vector3d& m_g, Eigen::Matrix3d& r_mg) {
  r_mg = rig.frame_to_global * f.mover_to_frame;                    // eq. 5.12
  m_g = rig.frame_to_global * f.position_m + rig.frame_in_global_m;  // eq. 5.13
}

}  // namespace mf::sensing
