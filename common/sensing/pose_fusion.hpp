#pragma once
// One mover's pose from whichever sensors the installation has (thesis ch. 5): the camera's pose as Vicon gives
// it, or the laser rig's displacements solved to a pose (§5.3); yaw extended to unlimited range (Algorithm 4.2).
// With both, the laser (the precise one, §5.5) is used wherever it solves, the camera elsewhere (the thesis's
// future work: cameras for range, lasers where precision is needed), and a switch does not jump: the output
// keeps the offset it had at the switch and lets it fade. A source not updated for 5 of its frames is stale.
// The frame counter advances by the active source's own frame steps, so Algorithm 4.1 can count frames across a
// switch. Allocation-free.
#include <cstdint>
#include <limits>
#include <optional>

#include "common/geometry/yaw_unwrap.hpp"
#include "common/sensing/laser_solver.hpp"

namespace mf::sensing {

using Pose6 = Eigen::Matrix<double, 6, 1>;  // x y z (m), alpha beta gamma (rad), global

enum class PoseSource : uint8_t { kNone = 0, kCamera = 1, kLaser = 2 };  // POSE_SOURCE_* in idl/sensor.idl

struct FusionSettings {
  bool has_camera = true;
  bool has_laser = false;
  double camera_period_s = 0.001;
  double laser_period_s = 0.002;
  int stale_frames = 5;
  double switch_fade_s = 0.2;  // time constant of the offset left by a switch
  LaserRig rig;                // calibrated frame pose; offsets already applied by laser-gw
};

struct FusedPose {
  bool valid = false;
  bool stale = false;
  PoseSource source = PoseSource::kNone;
  uint32_t frame_number = 0;
  int64_t measured_ns = 0;
  Pose6 pose = Pose6::Constant(std::numeric_limits<double>::quiet_NaN());
};

class PoseFusion {
 public:
  void configure(const FusionSettings& s);
  // A camera frame (valid false when occluded or rejected).
  void camera(uint32_t frame, int64_t measured_ns, bool valid, const Pose6& pose_in_global);
  // A laser frame: eight displacements (m, offsets applied) and their validity.
  LaserSolveStatus laser(uint32_t frame, int64_t measured_ns, const double* displacement_m, const bool* valid);
  // At `now_ns`: a new output if a source brought a pose or a staleness changed since the last call.
  std::optional<FusedPose> update(int64_t now_ns);
  const FusedPose& last() const { return out_; }

 private:
  struct Source {
    bool fresh = false;       // a valid pose arrived since the last update
    bool ever = false;
    uint32_t frame = 0;
    uint32_t last_used_frame = 0;
    int64_t measured_ns = 0;
    int64_t arrived_ns = 0;   // of its last valid pose
    Pose6 pose = Pose6::Zero();
    bool stale(int64_t now, double period_s, int frames) const {
      return !ever || now - arrived_ns > static_cast<int64_t>(frames * period_s * 1e9);
    }
  };
  FusionSettings s_;
  Source camera_, laser_;
  int64_t last_now_ = 0;
  Pose6 offset_ = Pose6::Zero();
  mf::geometry::YawUnwrap yaw_;
  mf::geometry::YawUnwrap camera_yaw_, laser_yaw_;
  FusedPose out_;
};

}  // namespace mf::sensing
