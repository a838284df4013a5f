#pragma once
// The simulation behind the hardware seam: a section's iPOS8010 drives (thesis §3.2-3.4) on a 2 kHz EtherCAT bus.
// Each drive: the CiA 402 state machine, two outputs each a 10 kHz PI current loop on its coil, a calibration
// factor within +-2 % between target ticks and current (§3.4.1), undervoltage when the DC bus sags. The bus: a
// command takes effect one cycle after it was sent, and the feedback of a cycle reaches the master two cycles
// later, so a target's response is seen 1.5 ms after it was sent (§3.3.2). Faults can be injected.
#include <array>
#include <cstdint>
#include <vector>

#include "common/drive/backend.hpp"
#include "common/drive/current_loop.hpp"

namespace mf::drive {

struct SimBackendParams {
  int drives = 32;
  double ticks_per_a = 1496;
  double calibration_tolerance = 0.02;
  double cycle_s = 0.0005;        // 2 kHz
  double undervoltage_v = 40;     // drives fault below this DC bus
  double idle_cycle_s = 0.010;    // a resting section's cycle (no bus watchdog to feed in a simulation)
  uint64_t seed = 1;
  CurrentLoopParams loop;
};

enum class InjectedFault { kNone, kOpenOutput1, kOpenOutput2, kSwappedOutputs, kNeverEnables, kLostCommunication };

class SimSectionBackend : public SectionBackend {
 public:
  explicit SimSectionBackend(const SimBackendParams& params);
  int drive_count() const override { return static_cast<int>(drives_.size()); }
  double cycle_s() const override { return params_.cycle_s; }
  double idle_cycle_s() const override { return params_.idle_cycle_s; }
  void cycle(const DriveCommand* commands, DriveFeedback* feedback) override;

  void set_bus_voltage(double volts) { bus_voltage_ = volts; }
  void inject(int drive, InjectedFault fault);
  // The physical current in a drive's output (what the plant feels), A.
  double coil_current_a(int drive, int output) const;
  double calibration(int drive) const { return drives_[drive].calibration; }

 private:
  struct Drive {
    DriveState state = DriveState::kNotReady;
    uint16_t previous_control = 0;
    uint16_t fault_code = kFaultNone;
    double calibration = 1.0;  // ticks per A of this drive / nominal
    std::array<CurrentLoop, 2> out;
    InjectedFault fault = InjectedFault::kNone;
  };
  SimBackendParams params_;
  std::vector<Drive> drives_;
  std::vector<DriveCommand> pending_;             // sent last cycle, applied this one
  std::vector<DriveFeedback> sampled_[2];         // feedback in flight: two cycles
  int slot_ = 0;
  double bus_voltage_ = 80;
};

}  // namespace mf::drive
