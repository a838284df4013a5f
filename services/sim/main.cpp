// sim: the plant simulator in real time (issue 4). The common/plant cores stepped at the installation's rate
// (10 kHz) against CLOCK_MONOTONIC: currents from mf/coil_feedback (what the amplifiers measured), the
// ground-truth magnetics, contact and eddy drag; the Vicon object stream and the laser frames out over UDP in
// their real formats; the true pose on mf/sim/truth at 1 kHz; faults injected on command. The plant thread sleeps
// until the next thing is due (a sensor frame's delivery, the truth) and then steps the plant up to that moment:
// a frame leaves within one plant step of its time, and the thread wakes about once a millisecond.
#include <time.h>

#include <algorithm>
#include <mutex>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "coilsPubSubTypes.h"
#include "common/dds/clock.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/geometry/euler.hpp"
#include "common/net/udp_socket.hpp"
#include "common/plant/camera_model.hpp"
#include "common/plant/from_config.hpp"
#include "common/plant/laser_model.hpp"
#include "common/plant/sim_fault.hpp"
#include "common/realtime/loop_stats.hpp"
#include "common/realtime/periodic_timer.hpp"
#include "common/realtime/thread_policy.hpp"
#include "common/sensing/laser_codec.hpp"
#include "common/service/runtime.hpp"
#include "common/translate/sim.hpp"
#include "posePubSubTypes.h"

namespace {

class SimService {
 public:
  SimService(mf::service::Runtime& rt, std::shared_ptr<const mf::plant::PlantModels> models)
      : rt_(rt),
        inst_(rt.installation()),
        models_(std::move(models)),
        plant_(mf::plant::make_plant(inst_, *models_, inst_.simulation().seed())),
        // Every sample, with the sections' report deadline: a resting section sends every 10 ms, not every 1.
        feedback_(rt.participant(), mf::dds::kSectionReportsTopic, &rt.events()),
        truth_(rt.participant(), mf::dds::kSimTruthTopic, &rt.events()),
        loop_stats_(rt.loop_stats("plant", 0.001)) {
    const auto& sensors = inst_.sensors();
    if (sensors.has_camera()) {
      camera_.emplace(mf::plant::camera_model_settings(inst_));
      camera_socket_.emplace(mf::net::UdpSocket::connect(sensors.camera().send_to(), static_cast<uint16_t>(sensors.camera().port())));
    }
    if (sensors.has_laser()) {
      laser_.emplace(mf::sensing::laser_rig(sensors.laser()), mf::plant::laser_model_settings(inst_));
      laser_socket_.emplace(mf::net::UdpSocket::connect(sensors.laser().send_to(), static_cast<uint16_t>(sensors.laser().port())));
    }
  }

  int run() {
    rt_.on_command([this](const mf::msg::Command& c) { return on_command(c); });
    std::thread loop([this] { realtime_loop(); });
    const auto& t = plant_->truth().pose;
    rt_.set_state(mf::service::Lifecycle::kActive,
                  fmt::format("{} coils at {:.0f} Hz; mover resting at ({:.1f}, {:.1f}) mm", plant_->coil_count(),
                              1.0 / plant_->settings().step_s, t[0] * 1e3, t[1] * 1e3));
    while (!rt_.wait_for_stop(std::chrono::milliseconds(200))) {
    }
    loop.join();
    return 0;
  }

 private:
  mf::service::CommandResult on_command(const mf::msg::Command& c) {
    if (c.kind() != mf::msg::CMD_SIM_FAULT) return {false, "the simulator takes simfault commands only"};
    mf::plant::SimFault f;
    if (auto why = mf::plant::parse_sim_fault(c.text().to_string(), f); !why.empty()) return {false, why};
    if (f.kind == mf::plant::SimFault::kOcclude && !camera_) return {false, "this installation has no camera"};
    if (f.kind == mf::plant::SimFault::kBlockLaser && !laser_) return {false, "this installation has no laser rig"};
    std::lock_guard lock(fault_mutex_);
    pending_ = f;
    return {true, "injected: " + c.text().to_string()};
  }

  void apply(const mf::plant::SimFault& f) {
    using K = mf::plant::SimFault;
    switch (f.kind) {
      case K::kOcclude: camera_->set_occluded(f.on); break;
      case K::kBlockLaser: laser_->set_blocked(f.head, f.on); break;
      case K::kForce: plant_->set_disturbance(f.values); break;
      case K::kPush: plant_->push(f.values); break;
      case K::kPlace: plant_->place_resting(f.values[0], f.values[1], f.values[2]); break;
    }
  }

  void emit_sensors(double t) {
    const auto& truth = plant_->truth();
    if (camera_) {
      camera_->observe(t, truth.pose);
      mf::plant::CameraFrameOut f;
      while (camera_->deliver(t, f)) {
        vicon_.frame_number = f.frame_number;
        vicon_.count = 1;
        mf::translate::to_vicon_object(f, inst_.movers(0).name(), vicon_.objects[0]);
        const size_t n = mf::sensing::encode_vicon(vicon_, datagram_.data(), datagram_.size());
        if (n) camera_socket_->send(datagram_.data(), n);
      }
    }
    if (laser_) {
      const auto& s = plant_->body().state();
      laser_->observe(t, plant_->body().origin_of(s), s.mover_to_global.toRotationMatrix());
      mf::sensing::LaserDatagram d;
      while (laser_->deliver(t, d)) {
        d.rig_id = static_cast<uint16_t>(inst_.sensors().laser().rig_id());
        const size_t n = mf::sensing::encode_laser(d, datagram_.data(), datagram_.size());
        if (n) laser_socket_->send(datagram_.data(), n);
      }
    }
  }

  // When (simulated seconds) the plant thread must next be awake: the next sensor frame's delivery or the truth.
  double next_due_s(double next_truth_s) const {
    double due = next_truth_s;
    if (camera_) due = std::min(due, camera_->next_delivery_s());
    if (laser_) due = std::min(due, laser_->next_delivery_s());
    return due;
  }

  void realtime_loop() {
    spdlog::info("plant thread: {}",
                 mf::realtime::ThreadPolicy::instance().enter("mf-plant", mf::realtime::ThreadClass::kLoop).text());
    mf::realtime::ThreadPolicy::prefault_stack();
    // Behind by more than 5 ms (the host stalled): let simulated time slip rather than spiral.
    constexpr double kTruthPeriodS = 0.001;
    const int max_steps_per_wake = static_cast<int>(0.005 / plant_->settings().step_s);
    const int64_t start = mf::dds::monotonic_ns();
    const double dt = plant_->settings().step_s;
    double slipped_s = 0, next_truth_s = 0;
    uint64_t overruns = 0;
    mf::msg::CoilFeedback fb;
    mf::msg::SimTruth truth;
    const uint16_t mover = static_cast<uint16_t>(inst_.movers(0).id());
    while (!rt_.stop_requested()) {
      if (fault_mutex_.try_lock()) {  // never wait for the command thread
        if (pending_) apply(*pending_);
        pending_.reset();
        fault_mutex_.unlock();
      }
      while (feedback_.take(fb)) plant_->set_section_currents(fb.section_id(), fb.measured_current_a().data(), fb.coil_count());
      const double target = static_cast<double>(mf::dds::monotonic_ns() - start) * 1e-9 - slipped_s;
      int steps = 0;
      while (plant_->truth().time_s + 0.5 * dt < target) {
        if (++steps > max_steps_per_wake) {
          slipped_s += target - plant_->truth().time_s;
          break;
        }
        plant_->step();
        emit_sensors(plant_->truth().time_s);
      }
      // The truth rides on the sensor frames' wake-ups, once a millisecond at most.
      if (plant_->truth().time_s >= next_truth_s - 0.1 * kTruthPeriodS) {
        mf::translate::to_sim_truth(plant_->truth(), mover, mf::dds::wall_ns(), truth);
        truth_.write(truth);
        next_truth_s = plant_->truth().time_s + kTruthPeriodS;
      }
      // Sleep until the next thing is due, on the same clock the steps follow (plus what slipped), rounded up to the
      // host's grid: the plant wakes with the fieldbus, and a frame leaves at most half a millisecond late (its
      // measurement time is exact).
      const int64_t wake_ns = mf::realtime::next_grid_point(start + static_cast<int64_t>((next_due_s(next_truth_s) + slipped_s) * 1e9));
      const timespec until{static_cast<time_t>(wake_ns / 1'000'000'000), static_cast<long>(wake_ns % 1'000'000'000)};
      clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr);
      const int64_t late = mf::dds::monotonic_ns() - wake_ns;
      const bool overran = late >= 1'000'000;
      overruns += overran;
      loop_stats_.record(late, overran);
    }
    spdlog::info("sim: {:.1f} s simulated, {:.3f} s slipped, {} wake-ups a millisecond or more late",
                 plant_->truth().time_s, slipped_s, overruns);
  }

  mf::service::Runtime& rt_;
  mf::config::Installation inst_;
  std::shared_ptr<const mf::plant::PlantModels> models_;
  std::unique_ptr<mf::plant::Plant> plant_;
  std::optional<mf::plant::CameraModel> camera_;
  std::optional<mf::plant::LaserModel> laser_;
  std::optional<mf::net::UdpSocket> camera_socket_, laser_socket_;
  mf::dds::Reader<mf::msg::CoilFeedbackPubSubType> feedback_;
  mf::dds::Writer<mf::msg::SimTruthPubSubType> truth_;
  mf::realtime::LoopStats& loop_stats_;
  mf::sensing::ViconFrame vicon_;
  std::array<uint8_t, 1024> datagram_{};
  std::mutex fault_mutex_;
  std::optional<mf::plant::SimFault> pending_;
};

}  // namespace

int main(int argc, char** argv) {
  return mf::service::Runtime::main(argc, argv, "sim", {}, [](mf::service::Runtime& rt) {
    std::shared_ptr<const mf::plant::PlantModels> models;
    try {
      models = mf::plant::load_plant_models(rt.installation());
    } catch (const std::exception& e) {
      spdlog::error("sim: {}", e.what());
      return 2;
    }
    SimService service(rt, std::move(models));
    return service.run();
  });
}
