#include "common/sensing/fusion_config.hpp"

#include "common/sensing/laser_calibration.hpp"

namespace mf::sensing {

FusionSettings fusion_settings(const mf::config::Installation& inst) {
  FusionSettings s;
  const auto& sensors = inst.sensors();
  s.has_camera = sensors.has_camera();
  s.has_laser = sensors.has_laser();
  s.stale_frames = static_cast<int>(inst.controller().safety().stale_frames());
  if (s.has_camera) s.camera_period_s = 1.0 / sensors.camera().frame_rate_hz();
  if (s.has_laser) {
    s.laser_period_s = 1.0 / sensors.laser().frame_rate_hz();
    s.rig = laser_rig(sensors.laser());
    if (!sensors.laser().calibration_file().empty())
      apply_calibration(load_calibration(sensors.laser().calibration_file()), s.rig);
  }
  return s;
}

}  // namespace mf::sensing
