#include "common/plant/camera_model.hpp"

#include <algorithm>
#include <cmath>

namespace mf::plant {

CameraModel::CameraModel(const CameraModelSettings& s)
    : s_(s), rng_(s.seed), period_s_(1.0 / (s.frame_rate_hz * (1 + s.clock_error_ppm * 1e-6))) {
  next_capture_s_ = period_s_ + s.capture_phase_s;
}

void CameraModel::observe(double t, const Eigen::Matrix<double, 6, 1>& truth) {
  while (next_capture_s_ <= t + 1e-12) {
    CameraFrameOut f;
    f.frame_number = frame_++;
    f.capture_time_s = next_capture_s_;
    f.occluded = forced_occlusion_ || (s_.occlusion_probability > 0 && uniform_(rng_) < s_.occlusion_probability);
    if (!f.occluded) {
      for (int a = 0; a < 6; ++a) f.pose[a] = truth[a] + s_.noise_sigma[a] * normal_(rng_);
      f.pose[5] = std::remainder(f.pose[5], 2 * M_PI);  // Vicon reports yaw in (-180, 180] degrees
    }
    double delivery = next_capture_s_ + s_.processing_delay_s + s_.period_jitter * period_s_ * normal_(rng_);
    if (uniform_(rng_) < s_.late_frame_probability) delivery += s_.late_frame_fraction * period_s_;
    f.delivery_time_s = std::max(delivery, last_delivery_s_);  // frames leave in order
    last_delivery_s_ = f.delivery_time_s;
    queue_.push_back(f);
    next_capture_s_ += period_s_;
  }
}

bool CameraModel::deliver(double t, CameraFrameOut& out) {
  if (queue_.empty() || queue_.front().delivery_time_s > t) return false;
  out = queue_.front();
  queue_.pop_front();
  return true;
}

double CameraModel::next_delivery_s() const {
  if (!queue_.empty()) return queue_.front().delivery_time_s;
  // Jitter is normal: 4 sigma early covers it; a frame is never earlier than the last one left.
  return std::max(last_delivery_s_, next_capture_s_ + s_.processing_delay_s - 4 * s_.period_jitter * period_s_);
}

}  // namespace mf::plant
