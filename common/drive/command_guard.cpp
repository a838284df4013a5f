#include "common/drive/command_guard.hpp"

#include <fmt/format.h>

namespace mf::drive {

std::string CommandGuard::refusal(SectionCommand command, int section_id) const {
  if (!carrying()) return "";
  const char* what = nullptr;
  switch (command) {
    case SectionCommand::kDrivesOff: what = "switching its drives off"; break;
    case SectionCommand::kFaultReset: what = "a fault reset"; break;
    case SectionCommand::kSelfTest: what = "the self-test"; break;
    case SectionCommand::kDrivesOn:
    case SectionCommand::kInjectFault:
    case SectionCommand::kOther: return "";  // nothing de-energised; a fault injection is the sim's test tool
  }
  return fmt::format("section {} carries a levitating mover and {} would drop it; land it first (ctl land, or "
                     "the same command with --land)",
                     section_id, what);
}

}  // namespace mf::drive
