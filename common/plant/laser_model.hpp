#pragma once
// The eight Keyence heads as the plant sees them (thesis §5.2, Table 5.2): the beams ray-cast against the mover's
// three plates at its true pose (the forward model of common/sensing/laser_geometry), each reading with its head's
// noise, out of range or off its plate reported as such, a head blocked on command reported as no signal. 500 Hz
// with a frame counter; delivered after the controller's delay.
#include <array>
#include <deque>
#include <random>

#include "common/sensing/laser_codec.hpp"
#include "common/sensing/laser_geometry.hpp"

namespace mf::plant {

struct LaserModelSettings {
  double frame_rate_hz = 500;
  double delay_s = 0.004;  // averaging and Ethernet/IP (laser_system.processing_delay_s)
  uint64_t seed = 2;
};

class LaserModel {
 public:
  // `rig` is where the heads truly are: the installation's, or a perturbed one for calibration tests.
  LaserModel(const mf::sensing::LaserRig& rig, const LaserModelSettings& s);
  void observe(double time_s, const Eigen::Vector3d& position_in_global, const Eigen::Matrix3d& mover_to_global);
  bool deliver(double time_s, mf::sensing::LaserDatagram& out);
  // When the next frame is due out (queued, or the next capture's), for a real-time plant that sleeps until then.
  double next_delivery_s() const { return queue_.empty() ? next_s_ + s_.delay_s : queue_.front().delivery_s; }
  void set_blocked(int head, bool blocked);
  const mf::sensing::LaserRig& rig() const { return rig_; }

 private:
  struct Pending {
    double delivery_s;
    mf::sensing::LaserDatagram frame;
  };
  mf::sensing::LaserRig rig_;
  LaserModelSettings s_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double period_s_;
  double next_s_;
  uint32_t frame_ = 1;
  std::array<bool, mf::sensing::kLaserHeads> blocked_{};
  std::deque<Pending> queue_;
};

}  // namespace mf::plant
