#pragma once
// A 5 kW DC supply of the stator (thesis §3.1, §3.4.2): 80 V with an output current limit (30 A on the prototype,
// 40 A each on the MagFloor, where one supply feeds two sections). Over the limit it cuts out, its drives see the
// bus collapse and fault (undervoltage), and it stays off until reset. The current it delivers is estimated from
// the coils' voltages and currents (the power they draw, over the bus voltage).
#include "common/drive/backend.hpp"

namespace mf::drive {

struct SupplyParams {
  double voltage_v = 80;
  double current_limit_a = 30;
  double trip_after_s = 0.01;  // over the limit this long: cut out
};

class SupplyModel {
 public:
  void configure(const SupplyParams& p) { p_ = p; }
  // One cycle with the supply delivering `current_a`; returns the bus voltage after it.
  double update(double current_a, double dt_s);
  void reset() { tripped_ = false; over_s_ = 0; }
  bool tripped() const { return tripped_; }
  double bus_voltage_v() const { return tripped_ ? 0.0 : p_.voltage_v; }

 private:
  SupplyParams p_;
  bool tripped_ = false;
  double over_s_ = 0;
};

// The supply current one section draws: its coils' net power, max(0, sum V I), over V_bus.
double section_supply_current_a(const DriveFeedback* feedback, int drives, double bus_voltage_v, double ticks_per_a);

}  // namespace mf::drive
