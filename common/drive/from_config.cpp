#include "common/drive/from_config.hpp"

#include <stdexcept>

namespace mf::drive {

SectionSetup section_setup(const mf::config::Installation& inst, int section_id) {
  const mf::config::Section* sec = nullptr;
  for (const auto& s : inst.stator().sections())
    if (static_cast<int>(s.id()) == section_id) sec = &s;
  if (!sec)
    throw std::runtime_error("section " + std::to_string(section_id) + " is not in installation " + inst.name());
  const auto& a = inst.amplifier();
  SectionSetup s;
  s.section.section_id = section_id;
  s.section.coil_count = static_cast<int>(sec->rows() * sec->cols());
  s.section.ticks_per_a = a.ticks_per_a();
  s.section.target_limit_a = a.target_limit_a();
  s.section.failsafe_ramp_s = a.failsafe_ramp_s();
  s.section.target_deadline_s = a.target_deadline_s();
  s.section.cycle_s = 1.0 / a.ethercat_rate_hz();
  s.backend.drives = s.section.drive_count();
  s.backend.ticks_per_a = a.ticks_per_a();
  s.backend.calibration_tolerance = a.calibration_tolerance();
  s.backend.cycle_s = s.section.cycle_s;
  s.backend.seed = inst.simulation().seed() * 1000 + static_cast<uint64_t>(section_id);
  s.backend.loop.kp_v_per_a = a.pi_kp_v_per_a();
  s.backend.loop.ki_v_per_a_s = a.pi_ki_v_per_a_s();
  s.backend.loop.period_s = 1.0 / a.pi_rate_hz();
  s.backend.loop.voltage_limit_v = a.output_voltage_limit_v();
  s.backend.loop.fuse_a = a.fuse_current_a();
  s.backend.loop.resistance_ohm = inst.stator().coil().resistance_ohm();
  s.backend.loop.inductance_h = inst.stator().coil().inductance_h();
  for (const auto& ps : inst.stator().power_supplies())
    if (ps.id() == sec->power_supply()) s.supply = {ps.voltage_v(), ps.current_limit_a(), ps.trip_delay_s()};
  for (const auto& other : inst.stator().sections())
    if (other.id() != sec->id() && other.power_supply() == sec->power_supply()) s.partner = static_cast<int>(other.id());
  return s;
}

InjectedFault parse_injected_fault(const std::string& name) {
  if (name == "open-output1") return InjectedFault::kOpenOutput1;
  if (name == "open-output2") return InjectedFault::kOpenOutput2;
  if (name == "swapped-outputs") return InjectedFault::kSwappedOutputs;
  if (name == "never-enables") return InjectedFault::kNeverEnables;
  if (name == "lost-communication") return InjectedFault::kLostCommunication;
  return InjectedFault::kNone;
}

}  // namespace mf::drive
