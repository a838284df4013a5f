#include <gtest/gtest.h>

#include <cmath>

#include "common/status/system_status.hpp"

namespace mf::status {
namespace {

SystemStatus sample() {
  SystemStatus s;
  s.installation = InstallationSummary{"prototype64-camera", "64 coils", 7, 1, 64, 1};
  s.services.push_back({"supervisor", "supervisor", "active", "host1", 1234, ""});
  MoverSummary m;
  m.id = 0;
  m.has_pose = m.pose_valid = true;
  m.pose_source = "camera";
  m.pose = {0.010, -0.0025, 0.006, 0, 0, M_PI / 2};
  m.has_controller = true;
  m.controller_state = "shut-off";
  m.shutoff_reason = "section-fault";
  m.shutoff_section = 3;
  s.movers[0] = m;
  s.sections[0] = SectionSummary{0, "active", 32, 32, 0, 4.5, 80};
  return s;
}

TEST(SystemStatus, TextShowsMillimetresDegreesAndTheShutoffReason) {
  const std::string text = render_text(sample());
  EXPECT_NE(text.find("installation prototype64-camera: 1 section, 64 coils, 1 mover configured, DDS domain 7"),
            std::string::npos) << text;
  EXPECT_NE(text.find("x   10.000 y   -2.500 z  6.000 mm"), std::string::npos) << text;
  EXPECT_NE(text.find("g   90.000 deg"), std::string::npos) << text;
  EXPECT_NE(text.find("controller shut-off (section-fault, section 3)"), std::string::npos) << text;
  EXPECT_NE(text.find("section 0: active    drives 32/32 enabled"), std::string::npos) << text;
}

TEST(SystemStatus, EmptySystemSaysNoMovers) {
  SystemStatus s;
  s.installation = InstallationSummary{"x", "", 0, 8, 768, 1};
  const std::string text = render_text(s);
  EXPECT_NE(text.find("movers: none reporting"), std::string::npos);
  EXPECT_NE(text.find("sections: none reporting"), std::string::npos);
  const auto j = render_json(s);
  EXPECT_TRUE(j["movers"].empty());
  EXPECT_EQ(j["installation"]["coils"], 768);
}

TEST(SystemStatus, JsonCarriesUnitsInNames) {
  const auto j = render_json(sample());
  EXPECT_DOUBLE_EQ(j["movers"][0]["pose"]["x_mm"].get<double>(), 10.0);
  EXPECT_NEAR(j["movers"][0]["pose"]["gamma_deg"].get<double>(), 90.0, 1e-12);
  EXPECT_EQ(j["movers"][0]["controller"]["shutoff_section"], 3);
  EXPECT_EQ(j["services"][0]["pid"], 1234);
  EXPECT_EQ(j["sections"][0]["drives_enabled"], 32);
}

}  // namespace
}  // namespace mf::status
