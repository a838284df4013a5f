#pragma once
// Command arguments as an operator types them: "x=10mm yaw=90deg", "circle r=120mm v=100mm/s loops=2".
// Every dimensioned value needs its unit (a bare "x=10" is refused: 10 m or 10 mm?); values come out in SI.
// One parser for magfloorctl (to refuse early) and the planner (which refuses again: it trusts no sender).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common/planner/planner.hpp"

namespace mf::planner {

struct ParseResult {
  bool ok = true;
  std::string error;  // names the token and what is wrong
};

struct GoalArgs {
  Vector6 target = Vector6::Zero();
  std::array<bool, 6> mask{};
};

// Keys: x, y, z (lengths), roll|alpha, pitch|beta, yaw|gamma (angles).
ParseResult parse_goal(const std::vector<std::string>& tokens, GoalArgs& out);

// First token the shape: circle (r), ellipse (rx, ry), figure8 (rx, ry), rectangle (w, h), square (side);
// then v (speed), a (acceleration), loops, and cx and cy (its centre; without them it starts where the mover is).
ParseResult parse_shape(const std::vector<std::string>& tokens, ShapeRequest& out);

std::vector<std::string> split_words(const std::string& text);
std::string join_words(const std::vector<std::string>& words);

}  // namespace mf::planner
