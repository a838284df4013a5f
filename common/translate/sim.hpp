#pragma once
// The plant simulator's outputs <-> mf/sim/truth and the Vicon object of a camera frame.
#include "common/plant/camera_model.hpp"
#include "common/plant/plant.hpp"
#include "common/sensing/vicon_codec.hpp"
#include "pose.h"

namespace mf::translate {

void to_sim_truth(const mf::plant::Truth& t, uint16_t mover_id, int64_t now_ns, mf::msg::SimTruth& msg);
// Vicon units (mm, rad) and name; an occluded frame is Vicon's all-zero object.
void to_vicon_object(const mf::plant::CameraFrameOut& f, const std::string& name, mf::sensing::ViconObject& o);

}  // namespace mf::translate
