#include "common/control/lift_check.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/geometry/euler.hpp"

namespace mf::control {

void LiftCheck::configure(const ControllerSettings& controller, const LiftCheckSettings& s,
                          const mf::magnetics::HarmonicModel* model, const mf::stator::CoilMap* map) {
  c_ = controller;
  s_ = s;
  model_ = model;
  map_ = map;
  selector_.configure(map, controller.activation_square_m, controller.max_active_coils);
  allocator_.configure(controller.allocation);
}

LiftVerdict LiftCheck::at(const Vector6& pose) const {
  LiftVerdict v;
  v.pose = pose;
  ActiveCoils active;
  selector_.select(pose[kX], pose[kY], pose[kGamma], active);  // §4.3, Fig. 4.5
  mf::magnetics::MoverPoseInGlobal p;
  p.position_m = {pose[kX], pose[kY], pose[kZ] + map_->height_at(pose[kX], pose[kY])};
  p.alpha_rad = pose[kAlpha];
  p.beta_rad = pose[kBeta];
  p.gamma_rad = pose[kGamma];
  mf::magnetics::WrenchMatrix gamma;
  mf::magnetics::harmonic_wrench_matrix(*model_, p, active.coils, gamma);  // eq. 4.5
  // The weight, held with the margin, as the mover feels it (eq. 4.7): about its centre of mass, no torque.
  const Eigen::Matrix3d r = mf::geometry::rotation_xyz(pose[kAlpha], pose[kBeta], pose[kGamma]);
  Wrench6 w = Wrench6::Zero();
  w.head<3>() = r.transpose() * Eigen::Vector3d(0, 0, s_.weight_n * s_.force_margin);
  const AllocationResult& a = allocator_.allocate(gamma, active.count, w);  // eq. 4.6, 4.8-4.10
  std::map<int, double> draw_a;  // by supply
  for (int i = 0; i < active.count; ++i) {
    const double current = a.current_a[i];
    v.max_current_a = std::max(v.max_current_a, std::abs(current));
    const auto supply = s_.supply_of_section.find(active.section_id[i]);
    if (supply == s_.supply_of_section.end()) continue;
    const auto params = s_.supplies.find(supply->second);
    if (params != s_.supplies.end()) draw_a[supply->second] += current * current * s_.coil_resistance_ohm / params->second.voltage_v;
  }
  if (a.status == AllocationStatus::kSingular) {
    v.ok = false;
    v.why = fmt::format("only {} coils under the mover: too few to hold it", active.count);
    return v;
  }
  if (a.status == AllocationStatus::kSaturated) {
    v.ok = false;
    v.why = fmt::format("{} coils would sit at the {:g} A limit and still not hold {:.0f} % of the weight", a.saturated,
                        c_.allocation.current_limit_a, s_.force_margin * 100);
    return v;
  }
  for (const auto& [id, amps] : draw_a) {
    v.supply_current_a = std::max(v.supply_current_a, amps);
    const double limit = s_.supplies.at(id).current_limit_a * s_.supply_margin;
    if (amps > limit) {
      v.ok = false;
      v.why = fmt::format("supply {} would draw {:.1f} A (its limit {:g} A, {:.0f} % of it allowed)", id, amps,
                          s_.supplies.at(id).current_limit_a, s_.supply_margin * 100);
      return v;
    }
  }
  return v;
}

double LiftCheck::steps_apart(const Vector6& a, const Vector6& b) const {
  const Vector6 d = b - a;
  return std::max(d.head<3>().norm() / s_.step_m, d.tail<3>().cwiseAbs().maxCoeff() / s_.step_rad);
}

LiftVerdict LiftCheck::along(const Vector6& from, const Vector6& to) const {
  const Vector6 d = to - from;
  const int steps = std::max(1, static_cast<int>(std::ceil(steps_apart(from, to))));
  LiftVerdict v;
  for (int k = 0; k <= steps; ++k) {
    v = at(from + d * (static_cast<double>(k) / steps));
    if (!v.ok) return v;
  }
  return v;
}

LiftVerdict LiftCheck::through(const Vector6& from, const std::vector<Vector6>& poses) const {
  LiftVerdict v = at(from);
  const Vector6* previous = &from;
  Vector6 checked = from;
  for (size_t i = 0; i < poses.size() && v.ok; previous = &poses[i], ++i) {
    if (steps_apart(*previous, poses[i]) > 1) {
      v = along(*previous, poses[i]);
    } else if (steps_apart(checked, poses[i]) >= 1 || i + 1 == poses.size()) {
      v = at(poses[i]);
    } else {
      continue;
    }
    checked = poses[i];
  }
  return v;
}

std::string LiftCheck::path_refusal(const Vector6& from, const std::vector<Vector6>& poses,
                                    const std::string& what) const {
  const LiftVerdict v = through(from, poses);
  if (v.ok) return "";
  return fmt::format("the coils cannot hold the mover on {}: at x {:.1f} mm, y {:.1f} mm, yaw {:.1f} deg {}", what,
                     v.pose[kX] * 1e3, v.pose[kY] * 1e3, v.pose[kGamma] * 180 / M_PI, v.why);
}

namespace {

// The points of a 5 mm grid within `radius_m` of the origin, nearest first (the origin first of all).
std::vector<Eigen::Vector2d> grid_offsets(double radius_m) {
  constexpr double kGrid = 0.005;
  const int n = static_cast<int>(radius_m / kGrid);
  std::vector<Eigen::Vector2d> out;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      if (std::hypot(i * kGrid, j * kGrid) <= radius_m) out.emplace_back(i * kGrid, j * kGrid);
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.norm() < b.norm(); });
  return out;
}

Vector6 shifted(Vector6 p, const Eigen::Vector2d& d) {
  p[kX] += d[0];
  p[kY] += d[1];
  return p;
}

}  // namespace

std::optional<Eigen::Vector2d> LiftCheck::nearest_site(const Vector6& from, const Vector6& to, double radius_m) const {
  for (const Eigen::Vector2d& d : grid_offsets(radius_m)) {
    Vector6 a = from;
    a[kX] = to[kX];
    a[kY] = to[kY];
    if (along(shifted(a, d), shifted(to, d)).ok) return Eigen::Vector2d(to[kX] + d[0], to[kY] + d[1]);
  }
  return std::nullopt;
}

std::optional<Eigen::Vector2d> LiftCheck::nearest_shift(double radius_m, const PathFor& path_for) const {
  for (const Eigen::Vector2d& d : grid_offsets(radius_m)) {
    const std::vector<Vector6> path = path_for(d);
    // A shift that fails mostly fails within its first poses: the search takes milliseconds.
    if (!path.empty() && through(path.front(), path).ok) return d;
  }
  return std::nullopt;
}

std::string LiftCheck::refusal(const Vector6& from, const Vector6& to) const {
  const LiftVerdict v = along(from, to);
  if (v.ok) return "";
  std::string text = fmt::format("the coils cannot hold the mover on the way: at x {:.1f} mm, y {:.1f} mm, yaw {:.1f} deg {}",
                                 v.pose[kX] * 1e3, v.pose[kY] * 1e3, v.pose[kGamma] * 180 / M_PI, v.why);
  const bool turns = std::abs(to[kGamma] - from[kGamma]) > s_.step_rad;
  if (const auto site = turns ? nearest_site(from, to, 0.04) : std::nullopt)
    text += fmt::format("; the same turn holds at x {:.1f} mm, y {:.1f} mm", (*site)[0] * 1e3, (*site)[1] * 1e3);
  return text;
}

}  // namespace mf::control
