// pose-fusion: mf/sensor/camera and/or mf/sensor/laser -> mf/pose, one per mover (thesis ch. 5), through the
// common/sensing/pose_fusion core: the laser solve of §5.3 (with the calibrated frame pose, §5.4), unlimited yaw
// (Algorithm 4.2), the sensor's frame counter, staleness after 5 frames, a jump-free fallback between sources.
// One loop thread, woken by the receive thread that hands it the newest frame (common/dds/latest_sample.hpp);
// nothing else is done on the receive thread.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/dds/clock.hpp"
#include "common/dds/latest_sample.hpp"
#include "common/dds/listeners.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/sensing/fusion_config.hpp"
#include "common/realtime/thread_policy.hpp"
#include "common/realtime/wakeup.hpp"
#include "common/service/runtime.hpp"
#include "common/translate/sensing.hpp"
#include "posePubSubTypes.h"
#include "sensorPubSubTypes.h"

namespace {

double stats_period_s(const mf::config::Installation& inst) {
  return inst.sensors().has_camera() ? 1.0 / inst.sensors().camera().frame_rate_hz()
                                     : 1.0 / inst.sensors().laser().frame_rate_hz();
}

int run(mf::service::Runtime& rt) {
  const auto& inst = rt.installation();
  const uint16_t mover = static_cast<uint16_t>(inst.movers(0).id());
  mf::sensing::PoseFusion fusion;
  fusion.configure(mf::sensing::fusion_settings(inst));
  if (inst.sensors().has_laser() && !inst.sensors().laser().calibration_file().empty())
    spdlog::info("pose-fusion: laser frame pose from {}", inst.sensors().laser().calibration_file());
  mf::realtime::Wakeup frame_arrived;
  const auto camera_filter = mf::dds::mover_filter(mf::dds::kCameraTopic, mover);
  std::optional<mf::dds::LatestSample<mf::msg::CameraFramePubSubType>> camera;
  std::optional<mf::dds::LatestSample<mf::msg::LaserFramePubSubType>> laser;
  if (inst.sensors().has_camera())
    camera.emplace(rt.participant(), mf::dds::kCameraTopic, &rt.events(), &camera_filter, [&] { frame_arrived.post(); });
  if (inst.sensors().has_laser())
    laser.emplace(rt.participant(), mf::dds::kLaserTopic, &rt.events(), nullptr, [&] { frame_arrived.post(); });
  mf::dds::Writer<mf::msg::MoverPosePubSubType> poses(rt.participant(), mf::dds::kPoseTopic, &rt.events());
  auto& stats = rt.loop_stats("sensor", stats_period_s(inst));
  rt.set_state(mf::service::Lifecycle::kActive,
               fmt::format("mover {} from {}{}", mover, camera ? "camera " : "", laser ? "laser" : ""));
  mf::msg::CameraFrame c;
  mf::msg::LaserFrame l;
  mf::msg::MoverPose out;
  mf::dds::RepeatLimiter unsolved_log;
  uint64_t unsolved = 0;
  double h[8];
  bool valid[8];
  spdlog::info("sensor thread: {}",
               mf::realtime::ThreadPolicy::instance().enter("mf-fusion", mf::realtime::ThreadClass::kLoop).text());
  mf::realtime::ThreadPolicy::prefault_stack();
  const auto period_ns = static_cast<int64_t>(stats_period_s(inst) * 1e9);
  int64_t last_frame_ns = 0;  // none yet: the first frame ends no gap
  // How late a frame is handled: from its writer's hand-over to now (the hosts of one floor share their clock).
  auto handled = [&](int64_t published_ns) {
    const int64_t late = mf::dds::wall_ns() - published_ns;
    stats.record(late, late >= period_ns);
    const int64_t now = mf::dds::monotonic_ns();
    if (last_frame_ns) stats.record_input_gap(now - last_frame_ns);
    last_frame_ns = now;
  };
  while (!rt.stop_requested()) {
    // Woken by a frame, or after 2 ms to notice staleness.
    frame_arrived.wait_for(std::chrono::milliseconds(2));
    if (camera && camera->take(c)) {
      handled(c.stamp().published_ns());
      fusion.camera(c.frame_number(), c.stamp().measured_ns(), c.valid(), mf::translate::pose6(c.pose_in_global()));
    }
    if (laser) {
      if (laser->take(l) && l.mover_id() == mover) {
        if (!camera) handled(l.stamp().published_ns());
        for (int k = 0; k < 8; ++k) {
          h[k] = l.displacement_m()[k];
          valid[k] = l.head_valid()[k];
        }
        const auto status = fusion.laser(l.frame_number(), l.stamp().measured_ns(), h, valid);
        if (status != mf::sensing::LaserSolveStatus::kSolved) {
          ++unsolved;
          if (unsolved_log.allow(mf::dds::wall_ns()))
            spdlog::warn("pose-fusion: laser frame {}: {} ({} so far)", l.frame_number(),
                         mf::sensing::laser_solve_status_name(status), unsolved);
        }
      }
    }
    const int64_t now = mf::dds::wall_ns();
    if (const auto fused = fusion.update(now)) {
      mf::translate::to_mover_pose(*fused, mover, mf::dds::wall_ns(), out);
      poses.write(out);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return mf::service::Runtime::main(argc, argv, "pose-fusion", {}, [](mf::service::Runtime& rt) { return run(rt); });
}
