#include "common/security/access_roles.hpp"

#include <gtest/gtest.h>

#include "common/config/loader.hpp"

namespace mf::security {
namespace {

const mf::config::TopicTable& table() {
  static const auto t = mf::config::load_topic_table(mf::config::default_topic_table_file());
  return t;
}

TEST(AccessRoles, AnIdentityNameIsARoleAndAnInstance) {
  EXPECT_EQ(role_of("amplifier/3"), "amplifier");
  EXPECT_EQ(role_of("camera-gw"), "camera-gw");
  EXPECT_EQ(role_of("spy/alice-laptop"), "spy");
  EXPECT_EQ(subject_name("controller/0"), "CN=controller/0,O=MagFloor");
  EXPECT_EQ(identity_folder("amplifier/3"), "amplifier.3");
  try {
    role_of("amplfier/3");
    FAIL() << "a misspelt role was taken";
  } catch (const SecurityError& e) {
    EXPECT_NE(std::string(e.what()).find("'amplfier' is not a role"), std::string::npos) << e.what();
  }
  EXPECT_THROW(role_of("spy/a,O=Other"), SecurityError);  // would change the subject's meaning
  EXPECT_THROW(role_of("spy/"), SecurityError);
  EXPECT_THROW(role_of("controller/0/1"), SecurityError);
}

TEST(AccessRoles, TheTableNamesOnlyKnownRoles) {
  const auto unknown = unknown_roles_in(table());
  EXPECT_TRUE(unknown.empty()) << unknown.front();
  mf::config::TopicTable typo = table();
  typo.mutable_topic(0)->add_readers("pose-fushion");
  ASSERT_EQ(unknown_roles_in(typo).size(), 1u);
  EXPECT_THROW(grant_for(typo, "controller"), SecurityError);
}

TEST(AccessRoles, OnlyTheControllerDrivesTheCoils) {
  for (const auto& role : known_roles()) {
    const auto grant = grant_for(table(), role.name);
    EXPECT_EQ(grant.publish.count("mf/coil_targets"), std::string(role.name) == "controller" ? 1u : 0u) << role.name;
  }
  EXPECT_EQ(grant_for(table(), "amplifier").subscribe.count("mf/coil_targets"), 1u);
}

// And the controller, which commands its sections through the same topic as it lifts (self-test, drives on).
TEST(AccessRoles, OnlyOperatorsAndTheControllerCommand) {
  for (const auto& role : known_roles()) {
    const auto grant = grant_for(table(), role.name);
    const bool commands = role.kind == RoleKind::kOperator || std::string(role.name) == "controller";
    EXPECT_EQ(grant.publish.count("mf/command") == 1, commands) << role.name;
    if (role.kind == RoleKind::kService) {
      EXPECT_EQ(grant.subscribe.count("mf/command"), 1u) << role.name;
    }
  }
}

TEST(AccessRoles, TheSpyAndTheRecorderReadEverythingAndWriteNothing) {
  for (const char* role : {"spy", "recorder"}) {
    const auto grant = grant_for(table(), role);
    EXPECT_TRUE(grant.publish.empty()) << role;
    EXPECT_EQ(grant.subscribe.size(), static_cast<size_t>(table().topic_size())) << role;
  }
}

TEST(AccessRoles, AServicePublishesWhatTheTableSaysItWrites) {
  const auto amplifier = grant_for(table(), "amplifier");
  EXPECT_EQ(amplifier.publish, (std::set<std::string>{"mf/coil_feedback", "mf/command/reply", "mf/events",
                                                      "mf/service/state", "mf/service/loop"}));
  EXPECT_EQ(amplifier.subscribe, (std::set<std::string>{"mf/coil_targets", "mf/controller/state", "mf/command"}));
  EXPECT_EQ(grant_for(table(), "laser-gw").publish.count("mf/service/loop"), 0u);  // no real-time loop
}

}  // namespace
}  // namespace mf::security
