#pragma once
// A trajectory as the thesis stores it for ILC (§7.3): one line per 1 ms step with six position targets and six
// feed-forward efforts. Text format (docs/trajectory-format.md): '#' comment lines, then twelve numbers a line,
// written with 17 significant digits so that a file round-trips bit for bit.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/planner/types.hpp"

namespace mf::planner {

struct Trajectory {
  double step_s = 0.001;
  std::vector<Vector6> position;     // reference per step
  std::vector<Vector6> feedforward;  // learned effort per step, zero when none
  size_t size() const { return position.size(); }
};

class TrajectoryFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws TrajectoryFileError naming the file, the line and what is wrong.
Trajectory read_trajectory(const std::filesystem::path& file);
void write_trajectory(const std::filesystem::path& file, const Trajectory& trajectory);

}  // namespace mf::planner
