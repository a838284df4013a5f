#include "common/translate/sim.hpp"

#include <algorithm>

namespace mf::translate {

void to_sim_truth(const mf::plant::Truth& t, uint16_t mover_id, int64_t now_ns, mf::msg::SimTruth& msg) {
  msg.mover_id(mover_id);
  msg.stamp().measured_ns(now_ns);
  msg.stamp().published_ns(now_ns);
  auto& p = msg.pose_in_global();
  p.x_m(t.pose[0]);
  p.y_m(t.pose[1]);
  p.z_m(t.pose[2]);
  p.alpha_rad(t.pose[3]);
  p.beta_rad(t.pose[4]);
  p.gamma_rad(t.pose[5]);
  auto& v = msg.velocity_in_global();
  v.x(t.velocity[0]);
  v.y(t.velocity[1]);
  v.z(t.velocity[2]);
  v.alpha(t.velocity[3]);
  v.beta(t.velocity[4]);
  v.gamma(t.velocity[5]);
  msg.resting(t.resting);
}

void to_vicon_object(const mf::plant::CameraFrameOut& f, const std::string& name, mf::sensing::ViconObject& o) {
  o = mf::sensing::ViconObject{};
  const size_t n = std::min(name.size(), mf::sensing::kViconNameBytes - 1);
  std::copy(name.begin(), name.begin() + static_cast<long>(n), o.name.begin());
  if (f.occluded) return;
  for (int i = 0; i < 3; ++i) {
    o.translation_mm[i] = f.pose[i] * 1e3;
    o.rotation_rad[i] = f.pose[3 + i];
  }
}

}  // namespace mf::translate
