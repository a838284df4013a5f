#pragma once
// Sensor wire formats and fusion <-> mf/sensor/camera, mf/sensor/laser and mf/pose.
#include "common/sensing/laser_codec.hpp"
#include "common/translate/axes.hpp"
#include "common/sensing/pose_fusion.hpp"
#include "common/sensing/vicon_codec.hpp"
#include "pose.h"
#include "sensor.h"

namespace mf::translate {

// A Vicon object in SI: mm to m; an all-zero object is Vicon's "occluded" and becomes valid = false, NaN pose.
void to_camera_frame(const mf::sensing::ViconObject& object, uint16_t mover_id, uint32_t frame_number, int64_t received_ns,
                     mf::msg::CameraFrame& msg);
// A laser datagram in SI with the calibration offsets added; heads not valid carry NaN.
void to_laser_frame(const mf::sensing::LaserDatagram& d, uint16_t mover_id, const std::array<double, 8>& offsets_m,
                    int64_t received_ns, mf::msg::LaserFrame& msg);
// The fused pose as published.
void to_mover_pose(const mf::sensing::FusedPose& p, uint16_t mover_id, int64_t now_ns, mf::msg::MoverPose& msg);

}  // namespace mf::translate
