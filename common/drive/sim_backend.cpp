#include "common/drive/sim_backend.hpp"

#include <cmath>
#include <random>

namespace mf::drive {

SimSectionBackend::SimSectionBackend(const SimBackendParams& p) : params_(p), drives_(static_cast<size_t>(p.drives)) {
  std::mt19937_64 rng(p.seed);
  std::uniform_real_distribution<double> cal(-p.calibration_tolerance, p.calibration_tolerance);
  for (auto& d : drives_) {
    d.calibration = 1.0 + cal(rng);
    for (auto& o : d.out) o.set_params(p.loop);
  }
  pending_.assign(drives_.size(), DriveCommand{});
  for (auto& s : sampled_) s.assign(drives_.size(), DriveFeedback{});
}

void SimSectionBackend::inject(int drive, InjectedFault fault) {
  Drive& d = drives_[drive];
  d.fault = fault;
  d.out[0].set_open_circuit(fault == InjectedFault::kOpenOutput1);
  d.out[1].set_open_circuit(fault == InjectedFault::kOpenOutput2);
  if (fault == InjectedFault::kLostCommunication) d.state = DriveState::kOffline;
}

double SimSectionBackend::coil_current_a(int drive, int output) const {
  return drives_[drive].out[output].current_a();
}

void SimSectionBackend::cycle(const DriveCommand* commands, DriveFeedback* feedback) {
  const int n = drive_count();
  // What reaches the master now was sampled two cycles ago.
  const int out_slot = slot_;
  for (int i = 0; i < n; ++i) feedback[i] = sampled_[out_slot][i];
  const int substeps = static_cast<int>(std::lround(params_.cycle_s / params_.loop.period_s));
  for (int i = 0; i < n; ++i) {
    Drive& d = drives_[i];
    const DriveCommand& cmd = pending_[i];  // latched from the previous cycle
    if (d.fault != InjectedFault::kLostCommunication && d.fault != InjectedFault::kNeverEnables) {
      const bool enabled = d.state == DriveState::kOperationEnabled;
      const bool undervoltage = enabled && bus_voltage_ < params_.undervoltage_v;
      const bool blown = d.out[0].fuse_blown() || d.out[1].fuse_blown();
      if (undervoltage) d.fault_code = kFaultUndervoltage;
      if (blown) d.fault_code = kFaultOvercurrent;
      d.state = next_state(d.state, cmd.control_word, d.previous_control, undervoltage || (blown && enabled));
      if (d.state != DriveState::kFault && (cmd.control_word & kControlFaultReset) && !(d.previous_control & kControlFaultReset)) {
        d.fault_code = kFaultNone;
        for (auto& o : d.out) {
          if (o.fuse_blown()) o.reset();
        }
      }
    } else if (d.fault == InjectedFault::kNeverEnables && d.state == DriveState::kNotReady) {
      d.state = DriveState::kSwitchOnDisabled;  // answers, but never leaves it
    }
    d.previous_control = cmd.control_word;
    const bool run = d.state == DriveState::kOperationEnabled;
    // Target ticks through this drive's own scaling (the +-2 % of §3.4.1); a swapped mapping sends each output's
    // target to the other output.
    double target[2];
    for (int o = 0; o < 2; ++o) {
      const int src = d.fault == InjectedFault::kSwappedOutputs ? 1 - o : o;
      target[o] = cmd.target_ticks[src] / (params_.ticks_per_a * d.calibration);
    }
    for (int k = 0; k < substeps; ++k)
      for (int o = 0; o < 2; ++o) d.out[o].step(target[o], run, bus_voltage_);
  }
  // Sample now; it reaches the master in two cycles.
  for (int i = 0; i < n; ++i) {
    const Drive& d = drives_[i];
    DriveFeedback& f = sampled_[out_slot][i];
    if (d.fault == InjectedFault::kLostCommunication) {
      f = DriveFeedback{};
      f.state = DriveState::kOffline;
      continue;
    }
    f.state = d.state;
    f.status_word = status_word(d.state);
    f.fault_code = d.fault_code;
    for (int o = 0; o < 2; ++o) {  // reported by the output it is measured on
      f.actual_ticks[o] = static_cast<int32_t>(std::lround(d.out[o].current_a() * params_.ticks_per_a));
      f.voltage_v[o] = static_cast<float>(d.out[o].voltage_v());
    }
    f.bus_voltage_v = static_cast<float>(bus_voltage_);
  }
  slot_ = 1 - slot_;
  for (int i = 0; i < n; ++i) pending_[i] = commands[i];
}

}  // namespace mf::drive
