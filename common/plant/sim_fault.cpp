#include "common/plant/sim_fault.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "common/config/quantity.hpp"

namespace mf::plant {
namespace {

bool number(const std::string& w, double& v) {
  try {
    size_t used = 0;
    v = std::stod(w, &used);
    return used == w.size() && std::isfinite(v);
  } catch (...) {
    return false;
  }
}

}  // namespace

std::string parse_sim_fault(const std::string& text, SimFault& f) {
  std::istringstream in(text);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  if (w.empty()) return "name a fault: occlude, block-laser, force, push or place";
  const std::string& what = w[0];
  auto on_off = [&](const std::string& s, bool& on) {
    if (s == "on") on = true;
    else if (s == "off") on = false;
    else return false;
    return true;
  };
  if (what == "occlude") {
    f.kind = SimFault::kOcclude;
    if (w.size() != 2 || !on_off(w[1], f.on)) return "occlude on|off";
    return "";
  }
  if (what == "block-laser") {
    f.kind = SimFault::kBlockLaser;
    double head = 0;
    if (w.size() != 3 || !number(w[1], head) || head < 1 || head > 8 || head != std::floor(head) || !on_off(w[2], f.on))
      return "block-laser HEAD(1-8) on|off";
    f.head = static_cast<int>(head) - 1;
    return "";
  }
  const bool force = what == "force", push = what == "push", place = what == "place";
  if (!force && !push && !place) return "unknown fault '" + what + "' (occlude, block-laser, force, push, place)";
  f.kind = force ? SimFault::kForce : push ? SimFault::kPush : SimFault::kPlace;
  const size_t lo = place ? 2 : 3, hi = place ? 3 : 6;
  if (w.size() - 1 < lo || w.size() - 1 > hi)
    return place ? "place X Y [YAW] (SI: m, rad; or with units: 10mm, 90deg)"
                 : what + " X Y Z [RX RY RZ] (SI: " + (force ? "N, N*m" : "m/s, rad/s") + "; or with units: " +
                       (force ? "5N, 200mN, 0.1N*m)" : "50mm/s, 10deg/s)");
  f.values.setZero();
  using mf::config::Dim;
  for (size_t i = 1; i < w.size(); ++i) {
    const bool linear = i <= 3;
    const Dim dim = place ? (i <= 2 ? Dim::kLength : Dim::kAngle)
                    : force ? (linear ? Dim::kForce : Dim::kTorque)
                            : (linear ? Dim::kSpeed : Dim::kAngularSpeed);
    static const char* kAxes[] = {"x", "y", "z", "rx", "ry", "rz"};
    double v = 0;
    // A bare number is SI, as these always took; a unit is converted (units as ctl goal takes them).
    if (auto why = mf::config::parse_quantity(w[i], dim, w[i], what + " " + (place && i == 3 ? "yaw" : kAxes[i - 1]), v, false);
        !why.empty())
      return why;
    f.values[static_cast<long>(i - 1)] = v;
  }
  if (force && f.values.head<3>().norm() > 500) return "a disturbance above 500 N is not a test";
  if (push && f.values.head<3>().norm() > 2) return "a push above 2 m/s is not a test";
  return "";
}

}  // namespace mf::plant
