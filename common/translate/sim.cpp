#include "common/translate/sim.hpp"

#include <algorithm>

#include "common/translate/axes.hpp"

namespace mf::translate {

void to_sim_truth(const mf::plant::Truth& t, uint16_t mover_id, int64_t now_ns, mf::msg::SimTruth& msg) {
  msg.mover_id(mover_id);
  msg.stamp().measured_ns(now_ns);
  msg.stamp().published_ns(now_ns);
  set_pose6(msg.pose_in_global(), t.pose);
  set_axis6(msg.velocity_in_global(), t.velocity);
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
