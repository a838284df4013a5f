// laser-gw: the laser controller's frames (docs/laser-format.md) -> mf/sensor/laser. Eight displacements in
// metres with the calibration offsets of §5.4.1 added (from the installation's calibration file), validity per
// head, the controller's frame counter. A frame that does not decode, or of another rig, is dropped, counted and
// logged at most once a second per reason.
#include <array>
#include <map>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/dds/clock.hpp"
#include "common/dds/listeners.hpp"
#include "common/dds/writer.hpp"
#include "common/net/port_reservation.hpp"
#include "common/net/udp_socket.hpp"
#include "common/sensing/laser_calibration.hpp"
#include "common/realtime/thread_policy.hpp"
#include "common/service/runtime.hpp"
#include "common/translate/sensing.hpp"
#include "sensorPubSubTypes.h"

namespace {


int run(mf::service::Runtime& rt, int port_override) {
  const auto& laser = rt.installation().sensors().laser();
  std::array<double, 8> offsets{};
  if (!laser.calibration_file().empty()) {
    offsets = mf::sensing::load_calibration(laser.calibration_file()).offsets_m;  // throws: exit 2 with the reason
    spdlog::info("laser-gw: calibration offsets from {}", laser.calibration_file());
  }
  const uint16_t mover = static_cast<uint16_t>(rt.installation().movers(0).id());
  const uint16_t port = static_cast<uint16_t>(port_override >= 0 ? port_override : static_cast<int>(laser.port()));
  auto socket = mf::net::UdpSocket::bind(laser.listen_address(), port);
  if (const std::string risk = mf::net::port_risk_warning(port); !risk.empty()) spdlog::warn("laser-gw: {}", risk);
  mf::dds::Writer<mf::msg::LaserFramePubSubType> writer(rt.participant(), mf::dds::kLaserTopic, &rt.events());
  rt.set_state(mf::service::Lifecycle::kActive,
               fmt::format("laser rig {} on {}:{}", laser.rig_id(), laser.listen_address(), socket.local_port()));
  std::array<uint8_t, 256> buffer{};
  std::map<int, mf::dds::DropCount> drops;
  mf::sensing::LaserDatagram frame;
  mf::msg::LaserFrame msg;
  spdlog::info("sensor thread: {}",
               mf::realtime::ThreadPolicy::instance().enter("mf-laser", mf::realtime::ThreadClass::kLoop).text());
  mf::realtime::ThreadPolicy::prefault_stack();
  while (!rt.stop_requested()) {
    const long n = socket.receive(buffer.data(), buffer.size(), 100);
    if (n <= 0) continue;
    const int64_t received = mf::dds::wall_ns();
    auto drop = [&](int reason, const std::string& what) {
      mf::dds::DropCount& d = drops[reason];
      if (d.add(received)) spdlog::warn("laser-gw: dropped a frame: {} ({} so far)", what, d.count);
    };
    const auto err = n > static_cast<long>(buffer.size())
                         ? mf::sensing::LaserDecodeError::kWrongSize
                         : mf::sensing::decode_laser(buffer.data(), static_cast<size_t>(n), frame);
    if (err != mf::sensing::LaserDecodeError::kNone) {
      drop(static_cast<int>(err), mf::sensing::laser_decode_error_name(err));
      continue;
    }
    if (frame.rig_id != laser.rig_id()) {
      drop(-1, fmt::format("rig {} is not this installation's rig {}", frame.rig_id, laser.rig_id()));
      continue;
    }
    mf::translate::to_laser_frame(frame, mover, offsets, received, msg);
    msg.stamp().published_ns(mf::dds::wall_ns());
    writer.write(msg);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int port = -1;
  return mf::service::Runtime::main(
      argc, argv, "laser-gw", [&](CLI::App& app) { app.add_option("--port", port, "UDP port (default: sensors.laser.port)"); },
      [&](mf::service::Runtime& rt) {
        if (!rt.installation().sensors().has_laser()) {
          spdlog::error("installation {} has no laser system", rt.installation().name());
          return 2;
        }
        return run(rt, port);
      });
}
