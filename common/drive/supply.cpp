#include "common/drive/supply.hpp"

#include <algorithm>

namespace mf::drive {

double SupplyModel::update(double current_a, double dt_s) {
  if (!tripped_) {
    over_s_ = current_a > p_.current_limit_a ? over_s_ + dt_s : 0.0;
    if (over_s_ >= p_.trip_after_s) tripped_ = true;
  }
  return bus_voltage_v();
}

double section_supply_current_a(const DriveFeedback* fb, int drives, double bus_voltage_v, double ticks_per_a) {
  if (bus_voltage_v <= 1.0) return 0.0;
  // The drives share the DC bus: a coil being driven down returns its energy to the bus, where the others draw it.
  double power = 0;
  for (int d = 0; d < drives; ++d)
    for (int o = 0; o < 2; ++o) power += static_cast<double>(fb[d].voltage_v[o]) * fb[d].actual_ticks[o] / ticks_per_a;
  return std::max(0.0, power) / bus_voltage_v;
}

}  // namespace mf::drive
