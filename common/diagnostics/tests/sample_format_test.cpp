#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/diagnostics/sample_format.hpp"

namespace mf::diagnostics {
namespace {

Fields pose_like() {
  return {{"mover_id", uint64_t{3}},
          {"stamp.measurement_ns", int64_t{-12}},
          {"stamp.publish_ns", int64_t{40}},
          {"position_m[0]", 0.1},
          {"position_m[1]", 1e-300},
          {"position_m[2]", std::numeric_limits<double>::quiet_NaN()},
          {"valid", true},
          {"detail", std::string("a, b")}};
}

TEST(SampleFormat, YamlNestsStructsAndInlinesScalarArrays) {
  EXPECT_EQ(yaml_text(pose_like()),
            "mover_id: 3\n"
            "stamp:\n"
            "  measurement_ns: -12\n"
            "  publish_ns: 40\n"
            "position_m: [0.1, 1e-300, nan]\n"
            "valid: true\n"
            "detail: \"a, b\"\n");
}

TEST(SampleFormat, YamlPrintsArraysOfStructsByElement) {
  const Fields f{{"heads[0].value", 1.5f}, {"heads[0].ok", true}, {"heads[1].value", 2.5f}, {"heads[1].ok", false}};
  EXPECT_EQ(yaml_text(f), "heads[0]:\n  value: 1.5\n  ok: true\nheads[1]:\n  value: 2.5\n  ok: false\n");
}

TEST(SampleFormat, JsonKeepsStructureAndWritesNonFiniteAsText) {
  const auto j = json_object(pose_like());
  EXPECT_EQ(j["mover_id"], 3u);
  EXPECT_EQ(j["stamp"]["publish_ns"], 40);
  ASSERT_TRUE(j["position_m"].is_array());
  EXPECT_DOUBLE_EQ(j["position_m"][0].get<double>(), 0.1);
  EXPECT_EQ(j["position_m"][2], "nan");
  EXPECT_EQ(j["detail"], "a, b");
}

TEST(SampleFormat, ValuesPrintInShortestRoundTripForm) {
  const double d = 0.1 + 0.2;
  EXPECT_EQ(std::stod(value_text(d)), d);
  EXPECT_EQ(value_text(0.1f), "0.1");  // a float prints as a float, not as its widened double
  EXPECT_EQ(std::stof(value_text(3.14159274f)), 3.14159274f);
}

}  // namespace
}  // namespace mf::diagnostics
