#pragma once
// A section's amplifier settings from an installation (thesis §3.2-3.4): its SectionConfig, the simulated drives
// behind the seam, its power supply and the section sharing that supply (the MagFloor: two a supply). Used by the
// amplifier service and the in-process harness alike.
#include <string>

#include "common/config/magfloor_config.pb.h"
#include "common/drive/section_controller.hpp"
#include "common/drive/sim_backend.hpp"
#include "common/drive/supply.hpp"

namespace mf::drive {

struct SectionSetup {
  SectionConfig section;
  SimBackendParams backend;
  SupplyParams supply;
  int partner = -1;  // another section on the same supply, -1 if none
};

// Throws std::runtime_error if the section is not in the installation.
SectionSetup section_setup(const mf::config::Installation& inst, int section_id);

// "open-output1", "open-output2", "swapped-outputs", "never-enables", "lost-communication"; kNone otherwise.
InjectedFault parse_injected_fault(const std::string& name);

}  // namespace mf::drive
