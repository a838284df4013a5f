#include "common/planner/arguments.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "common/config/quantity.hpp"

namespace mf::planner {
namespace {

using mf::config::Dim;

// "key=value[unit]" with the key expected to have dimension `dim`.
ParseResult value_of(const std::string& token, const std::string& key, Dim dim, double& out) {
  if (auto why = mf::config::parse_quantity(token.substr(key.size() + 1), dim, token, key, out); !why.empty())
    return {false, why};
  return {};
}

ParseResult split_key(const std::string& token, std::string& key) {
  const auto eq = token.find('=');
  if (eq == std::string::npos || eq == 0) return {false, fmt::format("'{}' is not key=value", token)};
  key = token.substr(0, eq);
  return {};
}

}  // namespace

std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

std::string join_words(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

ParseResult parse_goal(const std::vector<std::string>& tokens, GoalArgs& out) {
  static const std::map<std::string, std::pair<int, Dim>> keys = {
      {"x", {kX, Dim::kLength}},         {"y", {kY, Dim::kLength}},         {"z", {kZ, Dim::kLength}},
      {"roll", {kAlpha, Dim::kAngle}},   {"alpha", {kAlpha, Dim::kAngle}},  {"pitch", {kBeta, Dim::kAngle}},
      {"beta", {kBeta, Dim::kAngle}},    {"yaw", {kGamma, Dim::kAngle}},    {"gamma", {kGamma, Dim::kAngle}}};
  out = GoalArgs{};
  if (tokens.empty()) return {false, "a goal needs at least one axis, e.g. x=10mm"};
  for (const auto& t : tokens) {
    std::string key;
    if (auto r = split_key(t, key); !r.ok) return r;
    const auto it = keys.find(key);
    if (it == keys.end()) return {false, fmt::format("'{}': unknown axis '{}' (x, y, z, roll, pitch, yaw)", t, key)};
    const auto [axis, dim] = it->second;
    if (out.mask[axis]) return {false, fmt::format("'{}': {} is given twice", t, key)};
    if (auto r = value_of(t, key, dim, out.target[axis]); !r.ok) return r;
    out.mask[axis] = true;
  }
  return {};
}

ParseResult parse_shape(const std::vector<std::string>& tokens, ShapeRequest& out) {
  out = ShapeRequest{};
  if (tokens.empty()) return {false, "name a shape: circle, ellipse, figure8, rectangle, square"};
  const std::string& kind = tokens[0];
  std::map<std::string, Dim> allowed = {{"v", Dim::kSpeed},      {"a", Dim::kAcceleration}, {"loops", Dim::kCount},
                                        {"cx", Dim::kLength},    {"cy", Dim::kLength}};
  if (kind == "circle") {
    out.kind = ShapeRequest::kCircle;
    allowed["r"] = Dim::kLength;
  } else if (kind == "ellipse" || kind == "figure8") {
    out.kind = kind == "ellipse" ? ShapeRequest::kEllipse : ShapeRequest::kFigureEight;
    allowed["rx"] = allowed["ry"] = Dim::kLength;
  } else if (kind == "rectangle") {
    out.kind = ShapeRequest::kRectangle;
    allowed["w"] = allowed["h"] = Dim::kLength;
  } else if (kind == "square") {
    out.kind = ShapeRequest::kRectangle;
    allowed["side"] = Dim::kLength;
  } else {
    return {false, fmt::format("unknown shape '{}' (circle, ellipse, figure8, rectangle, square)", kind)};
  }
  bool centred_x = false, centred_y = false;
  for (size_t i = 1; i < tokens.size(); ++i) {
    const auto& t = tokens[i];
    std::string key;
    if (auto r = split_key(t, key); !r.ok) return r;
    const auto it = allowed.find(key);
    if (it == allowed.end()) {
      std::string names;
      for (const auto& [k, d] : allowed) names += (names.empty() ? "" : ", ") + k;
      return {false, fmt::format("'{}': a {} takes {}", t, kind, names)};
    }
    double v = 0;
    if (auto r = value_of(t, key, it->second, v); !r.ok) return r;
    if (key == "r") out.radius_x_m = out.radius_y_m = v;
    else if (key == "rx") out.radius_x_m = v;
    else if (key == "ry") out.radius_y_m = v;
    else if (key == "w") out.width_m = v;
    else if (key == "h") out.height_m = v;
    else if (key == "side") out.width_m = out.height_m = v;
    else if (key == "v") out.speed_m_per_s = v;
    else if (key == "a") out.acceleration_m_per_s2 = v;
    else if (key == "loops") out.loops = static_cast<int>(v);
    else if (key == "cx") out.centre_m.x() = v, centred_x = true;
    else if (key == "cy") out.centre_m.y() = v, centred_y = true;
  }
  if (centred_x != centred_y) return {false, "a centre needs both cx and cy"};
  out.centred = centred_x;
  return {};
}

}  // namespace mf::planner
