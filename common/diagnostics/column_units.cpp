#include "common/diagnostics/column_units.hpp"

#include <array>
#include <regex>
#include <utility>

namespace mf::diagnostics {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool contains(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

}  // namespace

std::string column_unit(const std::string& raw_path) {
  static const std::regex index(R"(\[\d+\])");
  const std::string path = std::regex_replace(raw_path, index, "");
  const auto dot = path.rfind('.');
  const std::string leaf = dot == std::string::npos ? path : path.substr(dot + 1);
  const std::string parent = dot == std::string::npos ? "" : path.substr(0, dot);
  // Axis6 members (x..gamma): the unit is the quantity's, linear for x, y, z and angular for the rest.
  const bool angular = leaf == "alpha" || leaf == "beta" || leaf == "gamma";
  if (angular || leaf == "x" || leaf == "y" || leaf == "z") {
    if (contains(parent, "effort") || contains(parent, "wrench") || contains(parent, "feedforward") || contains(parent, "force"))
      return angular ? "N*m" : "N";
    if (contains(parent, "velocity")) return angular ? "rad/s" : "m/s";
    if (contains(parent, "error") || contains(parent, "position")) return angular ? "rad" : "m";
  }
  // Longest suffixes first: "_m_per_s" before "_s", "_rad_per_s" before "_s".
  static const std::array<std::pair<const char*, const char*>, 14> suffixes{{
      {"_m_per_s", "m/s"}, {"_rad_per_s", "rad/s"}, {"_ns", "ns"}, {"_us", "us"}, {"_ms", "ms"}, {"_rad", "rad"},
      {"_deg", "deg"}, {"_hz", "Hz"}, {"_kg", "kg"}, {"_nm", "N*m"}, {"_m", "m"}, {"_a", "A"}, {"_v", "V"}, {"_s", "s"}}};
  for (const auto& [suffix, unit] : suffixes)
    if (ends_with(leaf, suffix)) return unit;
  if (leaf == "n" || ends_with(leaf, "_n")) return "N";
  return "";
}

}  // namespace mf::diagnostics
