#pragma once

namespace mf::testing {

// How late, in wall time, a section may go fail-safe after its targets stop, beyond its deadline, in the system
// tests. The section controller counts the deadline in its own loop's time, at most two periods per cycle
// (common/drive/section_controller.cpp): a host that stalls the loop postpones the fail-safe by the stall, by
// design (a frozen host is no fault of the controller's). The exact count is held in the section controller's unit
// test; eight 2 kHz loops beside the test on two shared cores stall for tens of ms at times (48.7 ms seen in CI).
inline constexpr double kFailsafeStallMarginS = 0.050;

}  // namespace mf::testing
