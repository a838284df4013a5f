#include "common/planner/trajectory.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace mf::planner {

Trajectory read_trajectory(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw TrajectoryFileError(file.string() + ": cannot be read");
  Trajectory t;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') {
      if (line.rfind("# step_s ", 0) == 0) t.step_s = std::strtod(line.c_str() + 9, nullptr);
      continue;
    }
    const char* p = line.c_str();
    double v[12];
    int n = 0;
    while (true) {
      while (*p == ' ' || *p == '\t') ++p;
      if (*p == '\0' || *p == '\r') break;
      char* end = nullptr;
      errno = 0;
      const double x = std::strtod(p, &end);
      if (end == p || (*end != ' ' && *end != '\t' && *end != '\0' && *end != '\r'))
        throw TrajectoryFileError(fmt::format("{}:{}: '{}' is not a number", file.string(), number,
                                              std::string(p, std::strcspn(p, " \t"))));
      if (!std::isfinite(x)) throw TrajectoryFileError(fmt::format("{}:{}: non-finite value", file.string(), number));
      if (n < 12) v[n] = x;
      ++n;
      p = end;
    }
    if (n != 12)
      throw TrajectoryFileError(fmt::format("{}:{}: expected 12 numbers (6 positions, 6 efforts), got {}", file.string(),
                                            number, n));
    t.position.push_back(Vector6(v));
    t.feedforward.push_back(Vector6(v + 6));
  }
  if (!(t.step_s > 0)) throw TrajectoryFileError(file.string() + ": step_s must be positive");
  if (t.position.empty()) throw TrajectoryFileError(file.string() + ": no steps");
  return t;
}

void write_trajectory(const std::filesystem::path& file, const Trajectory& t) {
  std::ofstream out(file);
  if (!out) throw TrajectoryFileError(file.string() + ": cannot be written");
  out << "# MagFloor trajectory v1 (docs/trajectory-format.md)\n";
  out << fmt::format("# step_s {:.17g}\n", t.step_s);
  out << "# x_m y_m z_m alpha_rad beta_rad gamma_rad ff_x_N ff_y_N ff_z_N ff_alpha_Nm ff_beta_Nm ff_gamma_Nm\n";
  for (size_t i = 0; i < t.size(); ++i) {
    const Vector6& p = t.position[i];
    const Vector6 f = i < t.feedforward.size() ? t.feedforward[i] : Vector6::Zero();
    out << fmt::format("{:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n",
                       p[0], p[1], p[2], p[3], p[4], p[5], f[0], f[1], f[2], f[3], f[4], f[5]);
  }
}

}  // namespace mf::planner
