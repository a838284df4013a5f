#include "common/config/quantity.hpp"

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace mf::config {
namespace {

struct Unit {
  const char* suffix;
  Dim dim;
  double to_si;
};

// Longest suffixes first so that "mm/s2" is not read as "mm".
constexpr Unit kUnits[] = {
    {"mm/s^2", Dim::kAcceleration, 1e-3}, {"mm/s2", Dim::kAcceleration, 1e-3}, {"m/s^2", Dim::kAcceleration, 1},
    {"m/s2", Dim::kAcceleration, 1},      {"deg/s", Dim::kAngularSpeed, M_PI / 180}, {"rad/s", Dim::kAngularSpeed, 1},
    {"mm/s", Dim::kSpeed, 1e-3},          {"m/s", Dim::kSpeed, 1},             {"N*m", Dim::kTorque, 1},
    {"Nm", Dim::kTorque, 1},              {"mN", Dim::kForce, 1e-3},           {"N", Dim::kForce, 1},
    {"um", Dim::kLength, 1e-6},           {"mm", Dim::kLength, 1e-3},          {"deg", Dim::kAngle, M_PI / 180},
    {"rad", Dim::kAngle, 1},              {"m", Dim::kLength, 1},
};

}  // namespace

const char* dim_name(Dim d) {
  switch (d) {
    case Dim::kLength: return "a length (m, mm, um)";
    case Dim::kAngle: return "an angle (deg, rad)";
    case Dim::kSpeed: return "a speed (m/s, mm/s)";
    case Dim::kAngularSpeed: return "an angular speed (rad/s, deg/s)";
    case Dim::kAcceleration: return "an acceleration (m/s2, mm/s2)";
    case Dim::kForce: return "a force (N, mN)";
    case Dim::kTorque: return "a torque (N*m, Nm)";
    case Dim::kCount: return "a whole number";
  }
  return "?";
}

std::string parse_quantity(const std::string& text, Dim dim, const std::string& token, const std::string& subject,
                           double& out, bool unit_required) {
  char* end = nullptr;
  const double number = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) return fmt::format("'{}': '{}' is not a number", token, text);
  if (!std::isfinite(number)) return fmt::format("'{}': not a finite number", token);
  const std::string unit(end);
  if (dim == Dim::kCount) {
    if (!unit.empty() || number != std::floor(number) || number < 1)
      return fmt::format("'{}': {} must be a whole number of at least 1", token, subject);
    out = number;
    return "";
  }
  if (unit.empty()) {
    if (unit_required) return fmt::format("'{}': give a unit, {} is {}", token, subject, dim_name(dim));
    out = number;
    return "";
  }
  for (const auto& u : kUnits) {
    if (unit == u.suffix) {
      if (u.dim != dim) return fmt::format("'{}': {} is {}", token, subject, dim_name(dim));
      out = number * u.to_si;
      return "";
    }
  }
  return fmt::format("'{}': unknown unit '{}'; {} is {}", token, unit, subject, dim_name(dim));
}

}  // namespace mf::config
