#include "common/drive/command_guard.hpp"

#include <gtest/gtest.h>

namespace mf::drive {
namespace {

TEST(CommandGuard, RefusesWhatWouldDropACarriedMoverAndSaysHowToLandFirst) {
  CommandGuard g;
  for (const auto c : {SectionCommand::kDrivesOff, SectionCommand::kFaultReset, SectionCommand::kSelfTest})
    EXPECT_EQ(g.refusal(c, 3), "") << "a section that carries nothing takes every command";
  g.set_carrying(true);
  const std::string off = g.refusal(SectionCommand::kDrivesOff, 3);
  EXPECT_NE(off.find("section 3 carries a levitating mover and switching its drives off would drop it"),
            std::string::npos) << off;
  EXPECT_NE(off.find("--land"), std::string::npos) << off;
  EXPECT_NE(g.refusal(SectionCommand::kSelfTest, 3).find("the self-test would drop it"), std::string::npos);
  EXPECT_NE(g.refusal(SectionCommand::kFaultReset, 3).find("a fault reset would drop it"), std::string::npos);
  EXPECT_EQ(g.refusal(SectionCommand::kDrivesOn, 3), "");
  EXPECT_EQ(g.refusal(SectionCommand::kInjectFault, 3), "") << "the sim's fault injection is a test tool";
  g.set_carrying(false);
  EXPECT_EQ(g.refusal(SectionCommand::kSelfTest, 3), "");
}

}  // namespace
}  // namespace mf::drive
