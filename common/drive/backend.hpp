#pragma once
// The hardware seam of an amplifier service: one stator section's drives on their fieldbus. Everything above it
// (the section's safety logic, the service) talks control words, target ticks and feedback, and does not know
// whether a simulation (SimSectionBackend) or an EtherCAT master answers. A hardware backend implements the same
// cycle() against the iPOS8010 process data (controlword, target torque; statusword, actual current, DC bus
// voltage) at 2 kHz.
#include <cstdint>

#include "common/drive/cia402.hpp"

namespace mf::drive {

inline constexpr int kMaxDrives = 64;  // two coils a drive: 128 coils a section at most

struct DriveCommand {
  uint16_t control_word = kControlDisableVoltage;
  int32_t target_ticks[2] = {0, 0};   // "torque" targets of outputs 1 and 2 (ticks, 1496 per A nominal, §3.4.1)
};

struct DriveFeedback {
  DriveState state = DriveState::kNotReady;
  uint16_t status_word = 0;
  uint16_t fault_code = kFaultNone;
  int32_t actual_ticks[2] = {0, 0};   // measured current, ticks
  float voltage_v[2] = {0, 0};        // output voltage
  float bus_voltage_v = 0;            // DC bus
};

class SectionBackend {
 public:
  virtual ~SectionBackend() = default;
  virtual int drive_count() const = 0;
  virtual double cycle_s() const = 0;  // the fieldbus period: 0.5 ms at 2 kHz
  // The longest the service may leave between two cycles while its section rests at 0 A with nothing to do
  // (FeedbackSchedule::resting). 0: never longer than cycle_s, as a real fieldbus must keep its drives' watchdogs
  // fed; a simulation has no bus to keep alive.
  virtual double idle_cycle_s() const { return 0; }
  // One fieldbus cycle: the commands go out, the inputs that arrived come back. Allocation-free, never blocks
  // longer than the cycle.
  virtual void cycle(const DriveCommand* commands, DriveFeedback* feedback) = 0;
};

}  // namespace mf::drive
