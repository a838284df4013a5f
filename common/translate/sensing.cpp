#include "common/translate/sensing.hpp"

#include <cmath>
#include <limits>

namespace mf::translate {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();


}  // namespace


void to_camera_frame(const mf::sensing::ViconObject& o, uint16_t mover_id, uint32_t frame, int64_t received_ns,
                     mf::msg::CameraFrame& msg) {
  msg.mover_id(mover_id);
  msg.frame_number(frame);
  msg.stamp().measured_ns(received_ns);
  bool all_zero = true;
  for (int i = 0; i < 3; ++i) all_zero = all_zero && o.translation_mm[i] == 0 && o.rotation_rad[i] == 0;
  msg.valid(!all_zero);
  mf::sensing::Pose6 p;
  if (all_zero) {
    p.setConstant(kNaN);
  } else {
    p << o.translation_mm[0] * 1e-3, o.translation_mm[1] * 1e-3, o.translation_mm[2] * 1e-3, o.rotation_rad[0],
        o.rotation_rad[1], o.rotation_rad[2];
  }
  set_pose6(msg.pose_in_global(), p);
}

void to_laser_frame(const mf::sensing::LaserDatagram& d, uint16_t mover_id, const std::array<double, 8>& offsets,
                    int64_t received_ns, mf::msg::LaserFrame& msg) {
  msg.rig_id(d.rig_id);
  msg.mover_id(mover_id);
  msg.frame_number(d.frame_number);
  msg.stamp().measured_ns(received_ns);
  for (int k = 0; k < 8; ++k) {
    const bool ok = d.status[k] == mf::sensing::LaserHeadStatus::kValid;
    msg.head_valid()[k] = ok;
    msg.displacement_m()[k] = ok ? d.displacement_mm[k] * 1e-3 + offsets[k] : kNaN;  // §5.4.1
  }
}

void to_mover_pose(const mf::sensing::FusedPose& p, uint16_t mover_id, int64_t now_ns, mf::msg::MoverPose& msg) {
  msg.mover_id(mover_id);
  msg.stamp().measured_ns(p.measured_ns);
  msg.stamp().published_ns(now_ns);
  msg.frame_number(p.frame_number);
  msg.source(static_cast<uint8_t>(p.source));
  msg.valid(p.valid);
  msg.stale(p.stale);
  set_pose6(msg.pose_in_global(), p.valid ? p.pose : mf::sensing::Pose6::Constant(kNaN));
}

}  // namespace mf::translate
