#include "common/diagnostics/installation_topics.hpp"

#include <gtest/gtest.h>

#include "common/config/loader.hpp"

namespace mf::diagnostics {
namespace {

mf::config::Installation load(const std::string& name) {
  return mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) + "/deploy/config/" + name + ".textproto");
}

TEST(InstallationTopics, ACameraFloorHasNoLaserWriterAndItsPoseComesAtTheCameraRate) {
  const auto t = installation_topics(load("prototype64-camera"));
  EXPECT_TRUE(t.absent_writers.count("laser-gw"));
  EXPECT_FALSE(t.absent_writers.count("camera-gw"));
  EXPECT_EQ(t.rate_hz.at("mf/pose"), t.rate_hz.at("mf/sensor/camera"));
  EXPECT_FALSE(t.rate_hz.count("mf/sensor/laser"));
}

TEST(InstallationTopics, TheLaserRigsPoseComesAtFiveHundredHertz) {
  const auto t = installation_topics(load("prototype64-laser"));
  EXPECT_TRUE(t.absent_writers.count("camera-gw"));
  EXPECT_EQ(t.rate_hz.at("mf/sensor/laser"), 500);
  EXPECT_EQ(t.rate_hz.at("mf/pose"), 500);
}

}  // namespace
}  // namespace mf::diagnostics
