// camera-gw: Vicon Tracker's UDP object stream (thesis §5.1) -> mf/sensor/camera. Binds the installation's
// camera address and port (51001), maps object names to mover ids, converts to SI and publishes each object with
// Vicon's frame number and the receive time. A malformed, truncated, oversized or unknown-object datagram is
// dropped and counted, and logged at most once a second per reason: it never produces a pose.
#include <array>
#include <map>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/dds/clock.hpp"
#include "common/dds/listeners.hpp"
#include "common/dds/writer.hpp"
#include "common/net/port_reservation.hpp"
#include "common/net/udp_socket.hpp"
#include "common/realtime/thread_policy.hpp"
#include "common/service/runtime.hpp"
#include "common/translate/sensing.hpp"
#include "sensorPubSubTypes.h"

namespace {


int run(mf::service::Runtime& rt, const std::string& listen, int port_override) {
  const auto& cam = rt.installation().sensors().camera();
  std::map<std::string, uint16_t> movers;
  for (const auto& m : rt.installation().movers()) movers[m.name()] = static_cast<uint16_t>(m.id());
  const uint16_t port = static_cast<uint16_t>(port_override >= 0 ? port_override : static_cast<int>(cam.port()));
  auto socket = mf::net::UdpSocket::bind(listen.empty() ? cam.listen_address() : listen, port);
  if (const std::string risk = mf::net::port_risk_warning(port); !risk.empty()) spdlog::warn("camera-gw: {}", risk);
  mf::dds::Writer<mf::msg::CameraFramePubSubType> writer(rt.participant(), mf::dds::kCameraTopic, &rt.events());
  rt.set_state(mf::service::Lifecycle::kActive,
               fmt::format("Vicon object stream on {}:{}, {} movers", listen.empty() ? cam.listen_address() : listen,
                           socket.local_port(), movers.size()));
  std::array<uint8_t, mf::sensing::kViconMaxDatagramBytes + 1> buffer{};
  std::map<int, mf::dds::DropCount> drops;  // by ViconError, plus -1 for unknown objects
  mf::sensing::ViconFrame frame;
  mf::msg::CameraFrame msg;
  uint64_t published = 0;
  auto drop = [&](int reason, const std::string& what, int64_t now) {
    mf::dds::DropCount& d = drops[reason];
    if (d.add(now)) spdlog::warn("camera-gw: dropped a datagram: {} ({} so far)", what, d.count);
  };
  auto& stats = rt.loop_stats("datagram", 1.0 / cam.frame_rate_hz());
  spdlog::info("sensor thread: {}",
               mf::realtime::ThreadPolicy::instance().enter("mf-camera", mf::realtime::ThreadClass::kLoop).text());
  mf::realtime::ThreadPolicy::prefault_stack();
  int64_t last_received = 0;
  while (!rt.stop_requested()) {
    const long n = socket.receive(buffer.data(), buffer.size(), 100);
    if (n <= 0) continue;
    const int64_t received = mf::dds::wall_ns();
    if (last_received) stats.record_input_gap(received - last_received);
    last_received = received;
    if (n > static_cast<long>(mf::sensing::kViconMaxDatagramBytes)) {
      drop(static_cast<int>(mf::sensing::ViconError::kOversized), fmt::format("oversized ({} bytes)", n), received);
      continue;
    }
    const auto err = mf::sensing::decode_vicon(buffer.data(), static_cast<size_t>(n), frame);
    if (err != mf::sensing::ViconError::kNone) {
      drop(static_cast<int>(err), mf::sensing::vicon_error_name(err), received);
      continue;
    }
    for (int i = 0; i < frame.count; ++i) {
      const auto it = movers.find(frame.objects[i].name.data());
      if (it == movers.end()) {
        drop(-1, fmt::format("unknown object '{}'", frame.objects[i].name.data()), received);
        continue;
      }
      mf::translate::to_camera_frame(frame.objects[i], it->second, frame.frame_number, received, msg);
      msg.stamp().published_ns(mf::dds::wall_ns());
      writer.write(msg);
      ++published;
      // A datagram has no send time: its lateness is the gateway's own time from receive to hand-over.
      stats.record(msg.stamp().published_ns() - received, false);
    }
  }
  uint64_t dropped = 0;
  for (const auto& [reason, d] : drops) dropped += d.count;
  spdlog::info("camera-gw: {} frames published, {} datagrams or objects dropped", published, dropped);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string listen;
  int port = -1;
  return mf::service::Runtime::main(
      argc, argv, "camera-gw",
      [&](CLI::App& app) {
        app.add_option("--listen", listen, "address to bind (default: sensors.camera.listen_address)");
        app.add_option("--port", port, "UDP port (default: sensors.camera.port)");
      },
      [&](mf::service::Runtime& rt) {
        if (!rt.installation().sensors().has_camera()) {
          spdlog::error("installation {} has no camera system", rt.installation().name());
          return 2;
        }
        return run(rt, listen, port);
      });
}
