#include "common/diagnostics/column_units.hpp"

#include <gtest/gtest.h>

namespace mf::diagnostics {
namespace {

TEST(ColumnUnit, FromTheContractsSuffixesAndAxes) {
  EXPECT_EQ(column_unit("pose_in_global.z_m"), "m");
  EXPECT_EQ(column_unit("pose_in_global.gamma_rad"), "rad");
  EXPECT_EQ(column_unit("measured_current_a[17]"), "A");
  EXPECT_EQ(column_unit("voltage_v[3]"), "V");
  EXPECT_EQ(column_unit("stamp.measured_ns"), "ns");
  EXPECT_EQ(column_unit("source_timestamp_ns"), "ns");
  EXPECT_EQ(column_unit("error_in_global.x_m"), "m");
  // Efforts and wrenches: N along x, y, z, N*m about them; velocities m/s and rad/s.
  EXPECT_EQ(column_unit("effort_p_in_global.x"), "N");
  EXPECT_EQ(column_unit("effort_ff_in_global.gamma"), "N*m");
  EXPECT_EQ(column_unit("wrench_in_global.alpha"), "N*m");
  EXPECT_EQ(column_unit("feedforward_in_global.z"), "N");
  EXPECT_EQ(column_unit("velocity_in_global.y"), "m/s");
  EXPECT_EQ(column_unit("velocity_in_global.beta"), "rad/s");
  EXPECT_EQ(column_unit("max_speed_m_per_s"), "m/s");
  // Counts, ids and flags have none.
  EXPECT_EQ(column_unit("cycle"), "");
  EXPECT_EQ(column_unit("section_id"), "");
  EXPECT_EQ(column_unit("enable"), "");
}

}  // namespace
}  // namespace mf::diagnostics
