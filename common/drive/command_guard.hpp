#pragma once
// Which operator commands an amplifier carries out while its section holds a mover up. Drives off, a fault reset
// (it re-runs the drives' CiA 402 start-up) and the self-test of §3.4.1 (it drives every coil in turn) each take
// the current from under the mover: the mover drops onto the cover sheet and the next enable meets a supply that
// the drop's back-EMF tripped. So while current flows in an active section they are refused, with the reason and
// the command that lands the mover first. DDS-free; the command thread asks, the fieldbus thread tells.
#include <atomic>
#include <string>

namespace mf::drive {

enum class SectionCommand { kDrivesOn, kDrivesOff, kFaultReset, kSelfTest, kInjectFault, kOther };

class CommandGuard {
 public:
  // From the fieldbus thread, every cycle: the section follows targets (active) and current flows in a coil
  // (FeedbackSchedule::carrying).
  void set_carrying(bool carrying) { carrying_.store(carrying, std::memory_order_relaxed); }
  bool carrying() const { return carrying_.load(std::memory_order_relaxed); }
  // Empty when `command` may run now; else why not, naming the section and what to do instead.
  std::string refusal(SectionCommand command, int section_id) const;

 private:
  std::atomic<bool> carrying_{false};
};

}  // namespace mf::drive
