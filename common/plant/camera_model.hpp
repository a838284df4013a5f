#pragma once
// The Vicon camera system as the plant sees it (thesis §5.1): frames captured at 1000 frames/s of the true pose
// with Table 5.3's noise per axis, delivered after a processing delay. Delivery jitters a little, and now and then
// a frame comes late and the next on time (Fig. 4.3), so a 1 kHz reader sees a duplicate and then a skip. An
// occluded frame carries Vicon's all-zero object. Deterministic for a seed.
#include <deque>
#include <random>

#include <Eigen/Core>

namespace mf::plant {

struct CameraModelSettings {
  double frame_rate_hz = 1000;
  double processing_delay_s = 0.0062;
  double period_jitter = 0.02;        // std of the delivery time, fraction of a period
  double late_frame_probability = 0.01;
  double late_frame_fraction = 0.7;   // how late, fraction of a period
  double occlusion_probability = 0;
  double capture_phase_s = 0.0005;   // first capture this long after the first period
  double clock_error_ppm = 20;       // the camera's clock runs fast by this much
  Eigen::Matrix<double, 6, 1> noise_sigma = Eigen::Matrix<double, 6, 1>::Zero();  // m and rad
  uint64_t seed = 1;
};

struct CameraFrameOut {
  uint32_t frame_number = 0;
  double capture_time_s = 0;
  double delivery_time_s = 0;
  bool occluded = false;
  Eigen::Matrix<double, 6, 1> pose = Eigen::Matrix<double, 6, 1>::Zero();  // translation m, XYZ Euler, gamma wrapped
};

class CameraModel {
 public:
  explicit CameraModel(const CameraModelSettings& s = {});
  // Each plant step: captures the frames due by `time_s` from the true pose at that time.
  void observe(double time_s, const Eigen::Matrix<double, 6, 1>& true_pose);
  // The next frame whose delivery time has come, if any.
  bool deliver(double time_s, CameraFrameOut& out);
  // When the next frame is due out: the first queued one's delivery time or, with none queued yet, the earliest the
  // next capture could be delivered. For a real-time plant that sleeps until then.
  double next_delivery_s() const;
  void set_occluded(bool on) { forced_occlusion_ = on; }
  const CameraModelSettings& settings() const { return s_; }

 private:
  CameraModelSettings s_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  double period_s_;
  double next_capture_s_ = 0;
  double last_delivery_s_ = 0;
  uint32_t frame_ = 1;
  bool forced_occlusion_ = false;
  std::deque<CameraFrameOut> queue_;
};

}  // namespace mf::plant
