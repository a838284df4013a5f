#include "common/sensing/pose_fusion.hpp"

#include <cmath>

namespace mf::sensing {

void PoseFusion::configure(const FusionSettings& s) {
  s_ = s;
  s_.rig.offsets_m.fill(0);  // laser-gw applied them
  camera_ = laser_ = Source{};
  offset_.setZero();
  out_ = FusedPose{};
}

void PoseFusion::camera(uint32_t frame, int64_t measured_ns, bool valid, const Pose6& pose) {
  camera_.frame = frame;
  if (!valid || !pose.allFinite()) return;
  camera_.pose = pose;
  camera_.pose[5] = camera_yaw_.update(pose[5]);  // Algorithm 4.2 on the source's own sequence
  camera_.measured_ns = measured_ns;
  camera_.arrived_ns = measured_ns;
  camera_.fresh = camera_.ever = true;
}

LaserSolveStatus PoseFusion::laser(uint32_t frame, int64_t measured_ns, const double* h, const bool* valid) {
  laser_.frame = frame;
  const LaserSolution sol = solve_laser_pose(s_.rig, h, valid);
  if (sol.status != LaserSolveStatus::kSolved) return sol.status;
  laser_.pose << sol.position_in_global_m, sol.euler_in_global_rad;
  laser_.pose[5] = laser_yaw_.update(laser_.pose[5]);
  laser_.measured_ns = measured_ns;
  laser_.arrived_ns = measured_ns;
  laser_.fresh = laser_.ever = true;
  return sol.status;
}

std::optional<FusedPose> PoseFusion::update(int64_t now) {
  const double dt = last_now_ > 0 ? static_cast<double>(now - last_now_) * 1e-9 : 0.0;
  last_now_ = now;
  const bool laser_ok = s_.has_laser && !laser_.stale(now, s_.laser_period_s, s_.stale_frames);
  const bool camera_ok = s_.has_camera && !camera_.stale(now, s_.camera_period_s, s_.stale_frames);
  // The precise source where it is there, the other where not; with neither, the last one used goes stale.
  Source* use = laser_ok ? &laser_ : camera_ok ? &camera_ : nullptr;
  const PoseSource source = laser_ok ? PoseSource::kLaser : camera_ok ? PoseSource::kCamera : out_.source;
  if (!use) {
    const bool was_stale = out_.stale;
    out_.stale = out_.source != PoseSource::kNone || s_.has_camera || s_.has_laser;
    if (out_.stale == was_stale) return std::nullopt;
    return out_;
  }
  if (!use->fresh && out_.source == source && !out_.stale) {
    // Nothing new; the offset still fades.
    offset_ *= dt > 0 ? std::exp(-dt / s_.switch_fade_s) : 1.0;
    return std::nullopt;
  }
  if (out_.valid && out_.source != source) {
    // A switch: carry the difference so the output does not jump, then let it fade.
    offset_ = out_.pose - use->pose;
    out_.frame_number += 1;
  } else {
    out_.frame_number += use->frame - use->last_used_frame;
    offset_ *= dt > 0 ? std::exp(-dt / s_.switch_fade_s) : 1.0;
  }
  if (!out_.valid) out_.frame_number = use->frame;
  use->last_used_frame = use->frame;
  use->fresh = false;
  out_.source = source;
  out_.valid = true;
  out_.stale = false;
  out_.measured_ns = use->measured_ns;
  out_.pose = use->pose + offset_;
  out_.pose[5] = yaw_.update(out_.pose[5]);
  return out_;
}

}  // namespace mf::sensing
