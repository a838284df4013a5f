#include "common/diagnostics/installation_topics.hpp"

namespace mf::diagnostics {

InstallationTopics installation_topics(const mf::config::Installation& inst) {
  InstallationTopics t;
  const auto& sensors = inst.sensors();
  if (!sensors.has_camera()) t.absent_writers.insert("camera-gw");
  if (!sensors.has_laser()) t.absent_writers.insert("laser-gw");
  if (sensors.has_camera()) t.rate_hz["mf/sensor/camera"] = sensors.camera().frame_rate_hz();
  if (sensors.has_laser()) t.rate_hz["mf/sensor/laser"] = sensors.laser().frame_rate_hz();
  // Fusion publishes a pose per frame of the source it follows (common/sensing/pose_fusion.hpp); with both, that
  // changes with where the mover is, and the table's own rate text stands.
  if (sensors.has_camera() && !sensors.has_laser()) t.rate_hz["mf/pose"] = sensors.camera().frame_rate_hz();
  if (sensors.has_laser() && !sensors.has_camera()) t.rate_hz["mf/pose"] = sensors.laser().frame_rate_hz();
  return t;
}

}  // namespace mf::diagnostics
