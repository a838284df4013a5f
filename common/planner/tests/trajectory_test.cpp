#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "common/planner/trajectory.hpp"

namespace mf::planner {
namespace {

std::filesystem::path tmp(const std::string& name) { return std::filesystem::temp_directory_path() / name; }

TEST(TrajectoryFile, RoundTripsBitExactly) {
  Trajectory t;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 500; ++i) {
    Vector6 p, f;
    for (int k = 0; k < 6; ++k) {
      p[k] = u(rng) * std::pow(10.0, -k);
      f[k] = u(rng) * 100;
    }
    t.position.push_back(p);
    t.feedforward.push_back(f);
  }
  t.position[3][0] = 1e-300;  // extremes too
  t.feedforward[7][5] = -0.0;
  write_trajectory(tmp("mf_traj_rt.txt"), t);
  const Trajectory back = read_trajectory(tmp("mf_traj_rt.txt"));
  ASSERT_EQ(back.size(), t.size());
  EXPECT_EQ(back.step_s, t.step_s);
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(back.position[i], t.position[i]) << i;  // exact equality
    EXPECT_EQ(back.feedforward[i], t.feedforward[i]) << i;
  }
  std::filesystem::remove(tmp("mf_traj_rt.txt"));
}

std::string error_of(const std::string& text) {
  std::ofstream(tmp("mf_traj_bad.txt")) << text;
  try {
    read_trajectory(tmp("mf_traj_bad.txt"));
  } catch (const TrajectoryFileError& e) {
    std::string m = e.what();
    return m.substr(tmp("mf_traj_bad.txt").string().size());
  }
  return "(read without error)";
}

TEST(TrajectoryFile, BadLinesNameTheLineAndTheProblem) {
  EXPECT_EQ(error_of("# c\n1 2 3 4 5 6 7 8 9 10 11 12\n1 2 3\n"), ":3: expected 12 numbers (6 positions, 6 efforts), got 3");
  EXPECT_EQ(error_of("1 2 3 4 5 six 7 8 9 10 11 12\n"), ":1: 'six' is not a number");
  EXPECT_EQ(error_of("1 2 3 4 5 nan 7 8 9 10 11 12\n"), ":1: non-finite value");
  EXPECT_EQ(error_of("# only comments\n"), ": no steps");
  EXPECT_THROW(read_trajectory("/nonexistent/t.txt"), TrajectoryFileError);
}

}  // namespace
}  // namespace mf::planner
