#pragma once
// When the planner publishes its reference on mf/reference: every step while it changes (1 kHz, the thesis's
// trajectory generator's rate, Appendix A), and while it holds still only every kHoldPeriodNs, since the
// controller holds the last reference it was given. A change goes out in the step it happens. DDS-free,
// allocation-free, for the planner's 1 kHz thread.
#include <cstdint>

#include "common/planner/planner.hpp"

namespace mf::planner {

inline constexpr int64_t kReferenceHoldPeriodNs = 20'000'000;  // within the reference's 50 ms deadline

class ReferenceSchedule {
 public:
  // True if the step's output at `now_ns` is to be published.
  bool due(const PlannerOutput& out, int64_t now_ns) {
    const bool changed = !published_ || out.position != last_.position || out.velocity != last_.velocity ||
                         out.feedforward != last_.feedforward || out.mode != last_.mode || out.log_run != last_.log_run ||
                         out.run_id != last_.run_id;
    if (!changed && now_ns - last_ns_ < kReferenceHoldPeriodNs) return false;
    last_ = out;
    last_ns_ = now_ns;
    published_ = true;
    return true;
  }

 private:
  PlannerOutput last_;
  int64_t last_ns_ = 0;
  bool published_ = false;
};

}  // namespace mf::planner
