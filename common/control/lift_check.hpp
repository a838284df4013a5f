#pragma once
// Whether the coils can hold the mover all along a motion, checked before the planner accepts it rather than found
// out by the supply cutting out under a levitating mover (issue 26: a yaw of 42 deg at x = 10 mm on the 64 coils).
// At each pose sampled along the path (2 mm, 1 deg apart): the coils the controller would select there (§4.3,
// Fig. 4.5), the harmonic model's Gamma (eq. 4.5) and the currents that make the wrench holding the mover's weight
// with a margin for control (eq. 4.6, with the saturation recalculation of eq. 4.8-4.10). A pose fails when that
// wrench cannot be reached within the coils' limit (§4.3.1: 9 A), or when the coils' resistive power over the bus
// voltage asks more current of a supply than its limit allows (§3.4.2), with a margin. DDS-free; not for the 1 kHz
// path (a path of 90 deg is ~100 allocations).
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/control/allocation.hpp"
#include "common/control/coil_selection.hpp"
#include "common/control/controller.hpp"

namespace mf::control {

struct LiftCheckSettings {
  double weight_n = 64.7;             // the mover's mass times g
  double force_margin = 1.25;         // hold this many times the weight: room for the controller's effort
  double supply_margin = 0.8;         // of a supply's current limit
  double coil_resistance_ohm = 2.6;
  struct Supply {
    double voltage_v = 80;
    double current_limit_a = 30;
  };
  std::map<int, Supply> supplies;         // by supply id
  std::map<int, int> supply_of_section;   // section id -> supply id
  double step_m = 0.002, step_rad = 0.0174533;  // sampling of a path
};

struct LiftVerdict {
  bool ok = true;
  Vector6 pose = Vector6::Zero();  // the first pose that fails (or the last one checked)
  double max_current_a = 0;        // the largest coil current there
  double supply_current_a = 0;     // the most loaded supply's draw there
  std::string why;                 // what fails there, with the figures and the limit
};

class LiftCheck {
 public:
  // `allocation`: the controller's (its current limit and saturation rule); the model and the map outlive this.
  void configure(const ControllerSettings& controller, const LiftCheckSettings& s, const mf::magnetics::HarmonicModel* model,
                 const mf::stator::CoilMap* map);
  double step_m() const { return s_.step_m; }  // the sampling of a path, along x and y
  // `pose`: x, y, the gap above the coils (the reference's z), roll, pitch, yaw.
  LiftVerdict at(const Vector6& pose) const;
  // Every pose on the straight path from `from` to `to` (the planner's ramps move all axes together).
  LiftVerdict along(const Vector6& from, const Vector6& to) const;
  // Every pose of a path from `from` on through `poses` in order (a shape's waypoints, a trajectory file's steps),
  // one a sampling step apart: where consecutive poses lie farther apart the straight way between them is sampled,
  // and poses closer than a step to the last one checked are passed over.
  LiftVerdict through(const Vector6& from, const std::vector<Vector6>& poses) const;
  // Empty when the path holds all along; else where it fails and why, `what` naming the motion ("this circle").
  std::string path_refusal(const Vector6& from, const std::vector<Vector6>& poses, const std::string& what) const;
  // The nearest (x, y) within `radius_m` of `to`'s where the same motion (from's yaw to to's, at that site) holds,
  // searched on a 5 mm grid; none if there is no such site.
  std::optional<Eigen::Vector2d> nearest_site(const Vector6& from, const Vector6& to, double radius_m) const;
  // Empty when the motion holds all along; else the refusal an operator reads: where it fails and why, and the
  // nearest site within 40 mm where the same motion would hold (§6.4: a full turn works between two coils).
  std::string refusal(const Vector6& from, const Vector6& to) const;
  // The shortest (dx, dy) within `radius_m`, on the same grid, for which the path `path_for(dx, dy)` (from its
  // first pose on) holds all along; none if there is no such shift. The caller says what a shift moves: a shape
  // centred elsewhere is approached from where the mover is, one that starts at the mover moves with its start.
  using PathFor = std::function<std::vector<Vector6>(const Eigen::Vector2d& shift_m)>;
  std::optional<Eigen::Vector2d> nearest_shift(double radius_m, const PathFor& path_for) const;

 private:
  ControllerSettings c_;
  LiftCheckSettings s_;
  double steps_apart(const Vector6& a, const Vector6& b) const;  // in sampling steps, linear or angular
  const mf::magnetics::HarmonicModel* model_ = nullptr;
  const mf::stator::CoilMap* map_ = nullptr;
  CoilSelector selector_;
  mutable WrenchAllocator allocator_;
};

}  // namespace mf::control
