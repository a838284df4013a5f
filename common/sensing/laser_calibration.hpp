#pragma once
// Laser calibration (thesis §5.4): the mover placed at a known reference pose, the readings give its pose in frame
// coordinates; the frame's rotation and position in global coordinates follow (eq. 5.14-5.15), and the offsets
// that move each reading onto the best fit (§5.4.1: expected readings at that pose minus the actual ones). Stored
// as JSON in the installation's calibration file and applied to every reading.
#include <filesystem>
#include <string>

#include "common/sensing/laser_geometry.hpp"

namespace mf::sensing {

struct LaserCalibration {
  Eigen::Matrix3d frame_to_global = Eigen::Matrix3d::Identity();  // R_f^g
  Eigen::Vector3d frame_in_global_m = Eigen::Vector3d::Zero();    // f^g
  std::array<double, kLaserHeads> offsets_m{};
};

// Throws std::invalid_argument when a head is invalid (none may be obstructed while calibrating) or no solve.
LaserCalibration calibrate_laser(const LaserRig& rig, const double* displacement_m, const bool* valid,
                                 const Eigen::Vector3d& reference_position_in_global,
                                 const Eigen::Matrix3d& reference_mover_to_global);
void apply_calibration(const LaserCalibration& c, LaserRig& rig);

// Throws std::runtime_error naming the file and what is wrong.
void save_calibration(const std::filesystem::path& file, const LaserCalibration& c);
LaserCalibration load_calibration(const std::filesystem::path& file);

}  // namespace mf::sensing
