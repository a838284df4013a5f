#include "common/sensing/laser_calibration.hpp"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/geometry/euler.hpp"
#include "common/sensing/laser_solver.hpp"

namespace mf::sensing {

LaserCalibration calibrate_laser(const LaserRig& rig, const double* h, const bool* valid, const Eigen::Vector3d& m_g,
                                 const Eigen::Matrix3d& r_mg) {
  for (int k = 0; k < kLaserHeads; ++k)
    if (!valid[k]) throw std::invalid_argument("laser head " + std::to_string(k + 1) + " is obstructed: calibrate with all eight");
  PoseInFrame f;
  const auto status = solve_in_frame(rig, h, valid, f);
  if (status != LaserSolveStatus::kSolved) throw std::invalid_argument(laser_solve_status_name(status));
  LaserCalibration c;
  c.frame_to_global = r_mg * f.mover_to_frame.transpose();  // eq. 5.14
  c.frame_in_global_m = m_g - c.frame_to_global * f.position_m;  // eq. 5.15
  const auto expected = expected_readings(rig, f);            // §5.4.1
  for (int k = 0; k < kLaserHeads; ++k) c.offsets_m[k] = expected[k].displacement_m - h[k];
  return c;
}

void apply_calibration(const LaserCalibration& c, LaserRig& rig) {
  rig.frame_to_global = c.frame_to_global;
  rig.frame_in_global_m = c.frame_in_global_m;
  rig.offsets_m = c.offsets_m;
}

void save_calibration(const std::filesystem::path& file, const LaserCalibration& c) {
  const Eigen::Vector3d e = mf::geometry::euler_xyz(c.frame_to_global);
  nlohmann::json j;
  j["frame_position_in_global_m"] = {c.frame_in_global_m.x(), c.frame_in_global_m.y(), c.frame_in_global_m.z()};
  j["frame_euler_xyz_rad"] = {e.x(), e.y(), e.z()};
  j["displacement_offsets_m"] = c.offsets_m;
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write the laser calibration");
  out << j.dump(2) << "\n";
}

LaserCalibration load_calibration(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read the laser calibration");
  LaserCalibration c;
  try {
    const auto j = nlohmann::json::parse(in);
    const auto p = j.at("frame_position_in_global_m").get<std::array<double, 3>>();
    const auto e = j.at("frame_euler_xyz_rad").get<std::array<double, 3>>();
    c.offsets_m = j.at("displacement_offsets_m").get<std::array<double, kLaserHeads>>();
    c.frame_in_global_m = {p[0], p[1], p[2]};
    c.frame_to_global = mf::geometry::rotation_xyz(e[0], e[1], e[2]);
    for (double o : c.offsets_m)
      if (!std::isfinite(o) || std::abs(o) > 0.005) throw std::runtime_error("an offset is not finite or above 5 mm");
  } catch (const std::exception& ex) {
    throw std::runtime_error(file.string() + ": " + ex.what());
  }
  return c;
}

}  // namespace mf::sensing
