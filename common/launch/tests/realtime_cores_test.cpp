#include <gtest/gtest.h>

#include <fstream>

#include "common/config/loader.hpp"
#include "common/launch/realtime_cores.hpp"

namespace mf::launch {
namespace {

mf::config::Installation load(const std::string& name) {
  return mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) + "/deploy/config/" + name + ".textproto");
}

TEST(RealtimeCores, ThePrototypeKeepsItsLoopsOnTheLastCore) {
  const auto r = local_realtime_cores(load("prototype64-camera"), {0, 1, 2, 3}, nullptr);
  EXPECT_EQ(r.cpus, "3");
  EXPECT_NE(r.why.find("simulation.realtime_cores: 1"), std::string::npos) << r.why;
}

TEST(RealtimeCores, MagFloorSpreadsItsLoopsOverTheLastTwoCores) {
  EXPECT_EQ(local_realtime_cores(load("magfloor-camera"), {0, 1}, nullptr).cpus, "0-1");
  EXPECT_EQ(local_realtime_cores(load("magfloor-camera"), {0, 1, 2, 3}, nullptr).cpus, "2-3");
  EXPECT_EQ(local_realtime_cores(load("magfloor-camera"), {0, 2, 5}, nullptr).cpus, "2,5");
}

TEST(RealtimeCores, AHostWithFewerCoresThanAskedGivesAllAndSaysSo) {
  const auto r = local_realtime_cores(load("magfloor-camera"), {0}, nullptr);
  EXPECT_EQ(r.cpus, "0");
  EXPECT_NE(r.why.find("this host has 1"), std::string::npos) << r.why;
}

TEST(RealtimeCores, TheEnvironmentWins) {
  const auto r = local_realtime_cores(load("magfloor-camera"), {0, 1, 2, 3}, "1");
  EXPECT_EQ(r.cpus, "1");
  EXPECT_EQ(r.why, "MAGFLOOR_RT_CPUS");
  EXPECT_EQ(local_realtime_cores(load("magfloor-camera"), {0, 1}, "").cpus, "0-1");  // set but empty: not set
}

TEST(RealtimeCores, TheSchemaRefusesZeroCores) {
  const std::string file = std::string(MAGFLOOR_SOURCE_ROOT) + "/deploy/config/prototype64-camera.textproto";
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const std::string simulation = "simulation {";
  ASSERT_NE(text.find(simulation), std::string::npos);
  text.insert(text.find(simulation) + simulation.size(), " realtime_cores: 0");
  try {
    mf::config::parse_installation(text, "zero-cores");
    FAIL() << "realtime_cores: 0 was accepted";
  } catch (const mf::config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("realtime_cores"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mf::launch
