#include "common/plant/laser_model.hpp"

#include <cmath>

namespace mf::plant {

LaserModel::LaserModel(const mf::sensing::LaserRig& rig, const LaserModelSettings& s)
    : rig_(rig), s_(s), rng_(s.seed), period_s_(1.0 / s.frame_rate_hz), next_s_(1.0 / s.frame_rate_hz) {}

void LaserModel::set_blocked(int head, bool blocked) {
  if (head >= 0 && head < mf::sensing::kLaserHeads) blocked_[head] = blocked;
}

void LaserModel::observe(double t, const Eigen::Vector3d& p_g, const Eigen::Matrix3d& r_mg) {
  using mf::sensing::LaserHeadStatus;
  while (next_s_ <= t + 1e-12) {
    const auto readings = mf::sensing::expected_readings(rig_, mf::sensing::to_frame(rig_, p_g, r_mg));
    Pending p;
    p.delivery_s = next_s_ + s_.delay_s;
    p.frame.rig_id = 0;
    p.frame.frame_number = frame_++;
    p.frame.timestamp_ns = static_cast<uint64_t>(std::llround(next_s_ * 1e9));
    for (int k = 0; k < mf::sensing::kLaserHeads; ++k) {
      const double noise = rig_.heads[k].noise_m * normal_(rng_);
      if (blocked_[k]) {
        p.frame.status[k] = LaserHeadStatus::kNoSignal;
      } else if (!readings[k].valid) {
        p.frame.status[k] = LaserHeadStatus::kOutOfRange;
      } else {
        p.frame.status[k] = LaserHeadStatus::kValid;
        p.frame.displacement_mm[k] = (readings[k].displacement_m + noise) * 1e3;
      }
    }
    queue_.push_back(p);
    next_s_ += period_s_;
  }
}

bool LaserModel::deliver(double t, mf::sensing::LaserDatagram& out) {
  if (queue_.empty() || queue_.front().delivery_s > t) return false;
  out = queue_.front().frame;
  queue_.pop_front();
  return true;
}

}  // namespace mf::plant
