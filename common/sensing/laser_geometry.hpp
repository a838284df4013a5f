#pragma once
// The laser rig (thesis §5.2, Fig. 5.4 and 5.8): eight Keyence heads fixed to a frame f, four looking down onto
// the mover's top plate, two along +x onto its -x side plate, two along -y onto its +y side plate. The forward
// model, pose -> displacements (§5.4.1's "reverse process"), is what calibration, the plant's ray-cast and the
// round-trip tests use; the solver (laser_solver.hpp) goes the other way.
#include <array>

#include <Eigen/Core>

#include "common/config/magfloor_config.pb.h"

namespace mf::sensing {

inline constexpr int kLaserHeads = 8;
enum class Plate : uint8_t { kTop, kMinusX, kPlusY };  // the plane each head sees: xy, yz, xz

struct LaserHead {
  Eigen::Vector3d emitter_in_frame_m = Eigen::Vector3d::Zero();   // P_h
  Eigen::Vector3d direction_in_frame = Eigen::Vector3d::UnitZ();  // unit beam direction
  double reference_m = 0.05;  // reading 0 at this distance; positive readings are closer (§5.3.1)
  double range_m = 0.01;
  double noise_m = 0;
  Plate plate = Plate::kTop;
};

struct LaserRig {
  std::array<LaserHead, kLaserHeads> heads{};
  double half_width_m = 0.1738;  // w_m
  double top_height_m = 0.0305;  // h_m
  double plate_half_length_m = 0.1683;  // each plate spans the mover's 336.6 mm
  double side_plate_bottom_m = 0.0;     // side plates from the magnets' bottom up to h_m
  Eigen::Matrix3d frame_to_global = Eigen::Matrix3d::Identity();  // R_f^g
  Eigen::Vector3d frame_in_global_m = Eigen::Vector3d::Zero();    // f^g
  std::array<double, kLaserHeads> offsets_m{};  // §5.4.1, added to every reading
};

struct PoseInFrame {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();           // m^f
  Eigen::Matrix3d mover_to_frame = Eigen::Matrix3d::Identity();   // R_m^f
};

// Throws std::invalid_argument naming the head whose beam meets no plate of the mover at its reference pose.
LaserRig laser_rig(const mf::config::LaserSystem& laser);

struct HeadReading {
  double displacement_m = 0;  // reference - distance
  bool valid = false;         // the beam meets its plate within the plate and within range
};

// §5.4.1: the readings the heads would give with the mover at `pose` (frame coordinates), without noise or offsets.
std::array<HeadReading, kLaserHeads> expected_readings(const LaserRig& rig, const PoseInFrame& pose);

// A global pose (m^g, R_m^g) in frame coordinates and back (eq. 5.12-5.13).
PoseInFrame to_frame(const LaserRig& rig, const Eigen::Vector3d& position_in_global, const Eigen::Matrix3d& mover_to_global);
void to_global(const LaserRig& rig, const PoseInFrame& f, Eigen::Vector3d& position_in_global, Eigen::Matrix3d& mover_to_global);

}  // namespace mf::sensing
