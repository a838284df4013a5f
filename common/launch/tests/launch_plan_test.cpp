#include <gtest/gtest.h>

#include <algorithm>

#include "common/config/loader.hpp"
#include "common/launch/launch_plan.hpp"

namespace mf::launch {
namespace {

mf::config::Installation load(const std::string& name) {
  return mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) + "/deploy/config/" + name + ".textproto");
}

int count(const std::vector<ProcessSpec>& plan, const std::string& exe) {
  return static_cast<int>(std::count_if(plan.begin(), plan.end(), [&](const auto& p) { return p.executable == exe; }));
}

TEST(LaunchPlan, MagFloorRunsOneAmplifierPerSection) {
  const auto plan = launch_plan(load("magfloor-camera"), {"/x.textproto", 12, "debug", ""});
  EXPECT_EQ(count(plan, "magfloor-amplifier"), 8);
  EXPECT_EQ(count(plan, "magfloor-camera-gw"), 1);
  EXPECT_EQ(count(plan, "magfloor-laser-gw"), 0);
  EXPECT_EQ(plan.front().executable, "magfloor-supervisor");
  const auto amp3 = std::find_if(plan.begin(), plan.end(), [](const auto& p) { return p.instance == "amplifier/3"; });
  ASSERT_NE(amp3, plan.end());
  const std::vector<std::string> want{"--config", "/x.textproto", "--domain",    "12",       "--log-level",
                                      "debug",    "--instance",   "amplifier/3", "--section", "3"};
  EXPECT_EQ(amp3->args, want);
}

TEST(LaunchPlan, LaserInstallationRunsTheLaserGateway) {
  const auto plan = launch_plan(load("prototype64-laser"), {"/y", 0, "info", ""});
  EXPECT_EQ(count(plan, "magfloor-amplifier"), 1);
  EXPECT_EQ(count(plan, "magfloor-laser-gw"), 1);
  EXPECT_EQ(count(plan, "magfloor-camera-gw"), 0);
  EXPECT_EQ(count(plan, "magfloor-controller"), 1);
}

TEST(LaunchPlan, AmplifiersStartBeforeControllersSoControllersStopFirst) {
  const auto plan = launch_plan(load("prototype64-camera"), {"/z", 0, "info", ""});
  auto pos = [&](const std::string& exe) {
    return std::find_if(plan.begin(), plan.end(), [&](const auto& p) { return p.executable == exe; }) - plan.begin();
  };
  EXPECT_LT(pos("magfloor-amplifier"), pos("magfloor-controller"));
  EXPECT_LT(pos("magfloor-sim"), pos("magfloor-amplifier"));
}

TEST(LaunchPlan, ASecurityDirectoryGoesToEveryService) {
  for (const auto& p : launch_plan(load("prototype64-camera"), {"/z", 0, "info", "/etc/magfloor/security"})) {
    const auto at = std::find(p.args.begin(), p.args.end(), "--security-dir");
    ASSERT_NE(at, p.args.end()) << p.instance;
    ASSERT_NE(at + 1, p.args.end());
    EXPECT_EQ(*(at + 1), "/etc/magfloor/security") << p.instance;
  }
  for (const auto& p : launch_plan(load("prototype64-camera"), {"/z", 0, "info", ""}))
    EXPECT_EQ(std::find(p.args.begin(), p.args.end(), "--security-dir"), p.args.end()) << p.instance;
}

}  // namespace
}  // namespace mf::launch
