// The 1 kHz CSV reads back bit for bit and refuses a broken file with its line.
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "common/experiment/series.hpp"

namespace {

TEST(SeriesCsv, RoundTripsExactly) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0, 1);
  std::vector<mf::harness::Sample> in(50);
  for (auto& s : in) {
    s.time_s = n(rng);
    for (auto* v : {&s.reference, &s.reference_velocity, &s.reference_used, &s.measured, &s.controlled, &s.truth, &s.effort, &s.feedforward, &s.magnetic_wrench})
      for (int a = 0; a < 6; ++a) (*v)[a] = n(rng) * 1e-3;
    s.max_current_a = n(rng);
    s.saturated_coils = 3;
    s.active_coils = 36;
    s.supply_current_a = n(rng);
    s.controller_state = 2;
    s.touching = true;
  }
  const auto file = std::filesystem::temp_directory_path() / "magfloor_series_test.csv";
  mf::experiment::write_series_csv(file, in);
  const auto out = mf::experiment::read_series_csv(file);
  ASSERT_EQ(out.size(), in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(out[i].time_s, in[i].time_s);
    EXPECT_EQ(out[i].measured, in[i].measured);
    EXPECT_EQ(out[i].reference_velocity, in[i].reference_velocity);
    EXPECT_EQ(out[i].feedforward, in[i].feedforward);
    EXPECT_EQ(out[i].magnetic_wrench, in[i].magnetic_wrench);
    EXPECT_EQ(out[i].active_coils, in[i].active_coils);
    EXPECT_EQ(out[i].max_current_a, in[i].max_current_a);
    EXPECT_EQ(out[i].touching, in[i].touching);
  }
  std::ofstream(file, std::ios::app) << "1,2,3\n";
  try {
    mf::experiment::read_series_csv(file);
    FAIL() << "a short row was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(":52:"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

}  // namespace
