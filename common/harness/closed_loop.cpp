#include "common/harness/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/control/from_config.hpp"
#include "common/control/startup_sequence.hpp"
#include "common/planner/from_config.hpp"
#include "common/sensing/fusion_config.hpp"
#include "common/sensing/laser_calibration.hpp"
#include "common/sensing/laser_codec.hpp"
#include "common/sensing/vicon_codec.hpp"
#include "common/translate/amplifier.hpp"
#include "common/translate/controller.hpp"
#include "common/translate/planner.hpp"
#include "common/translate/sensing.hpp"
#include "common/translate/sim.hpp"
#include "sensor.h"

namespace mf::harness {

namespace md = mf::drive;

// One amplifier service's worth: the section core, its simulated drives and supply, and the samples that would
// travel on mf/coil_targets and mf/coil_feedback.
struct ClosedLoop::Section {
  explicit Section(const md::SectionSetup& s) : setup(s), backend(s.backend) {
    core.configure(s.section);
    supply.configure(s.supply);
    bus_v = s.supply.voltage_v;
  }
  md::SectionSetup setup;
  md::SectionController core;
  md::SimSectionBackend backend;
  md::SupplyModel supply;
  std::array<md::DriveFeedback, md::kMaxDrives> feedback{};
  std::array<float, md::kMaxCoils> physical_a{};
  mf::msg::CoilTargets targets;
  bool new_targets = false;
  mf::msg::CoilFeedback report;
  bool have_report = false;
  double own_current_a = 0, bus_v = 80;
  int partner_slot = -1;
  bool request_on = false, request_self_test = false;
  bool self_test_done = false;
  uint64_t cycle = 0;
};

ClosedLoop::ClosedLoop(const mf::config::Installation& inst, std::shared_ptr<const mf::plant::PlantModels> models,
                       const mf::magnetics::HarmonicModel& model, const ClosedLoopOptions& options)
    : inst_(inst), models_(std::move(models)), model_(model), map_(mf::stator::CoilMap::from_config(inst.stator())) {
  inst_.mutable_simulation()->set_seed(options.seed);
  plant_ = mf::plant::make_plant(inst_, *models_, options.seed);
  step_ns_ = static_cast<int64_t>(std::llround(plant_->settings().step_s * 1e9));
  const int64_t period_ns = static_cast<int64_t>(std::llround(1e9 / inst_.controller().rate_hz()));
  const int64_t fieldbus_ns = static_cast<int64_t>(std::llround(1e9 / inst_.amplifier().ethercat_rate_hz()));
  if (period_ns % step_ns_ != 0 || fieldbus_ns % step_ns_ != 0 || period_ns % fieldbus_ns != 0)
    throw std::runtime_error("the harness needs the controller and fieldbus periods to be whole plant steps");
  plant_steps_per_cycle_ = static_cast<int>(period_ns / step_ns_);
  plant_steps_per_fieldbus_ = static_cast<int>(fieldbus_ns / step_ns_);

  const auto& mover = inst_.movers(0);
  mover_id_ = static_cast<uint16_t>(mover.id());
  mover_name_ = mover.name();
  plant_->place_resting(mover.start_x_m(), mover.start_y_m(), mover.start_yaw_rad());
  const auto& sensors = inst_.sensors();
  if (sensors.has_camera()) camera_.emplace(mf::plant::camera_model_settings(inst_));
  if (sensors.has_laser()) {
    laser_.emplace(mf::sensing::laser_rig(sensors.laser()), mf::plant::laser_model_settings(inst_));
    if (!sensors.laser().calibration_file().empty())
      laser_offsets_m_ = mf::sensing::load_calibration(sensors.laser().calibration_file()).offsets_m;
  }
  fusion_.configure(mf::sensing::fusion_settings(inst_));

  auto pc = mf::planner::planner_config(inst_);
  pc.inline_ilc = true;
  planner_.configure(pc);
  planner_.set_coil_heights(&map_);
  planner_.reset(mf::planner::start_pose(inst_, 0));
  controller_.configure(mf::control::controller_settings(inst_, 0), &model_, &map_);

  int max_id = 0;
  for (const auto& s : inst_.stator().sections()) max_id = std::max(max_id, static_cast<int>(s.id()));
  slot_of_id_.assign(static_cast<size_t>(max_id) + 1, -1);
  for (const auto& s : inst_.stator().sections()) {
    auto setup = md::section_setup(inst_, static_cast<int>(s.id()));
    slot_of_id_[s.id()] = static_cast<int>(sections_.size());
    sections_.push_back(std::make_unique<Section>(setup));
  }
  for (auto& s : sections_)
    if (s->setup.partner >= 0) s->partner_slot = slot_of_id_[s->setup.partner];
  run_self_test_ = options.run_self_test;
  samples_.reserve(60'000);  // a minute; longer runs grow it
}

ClosedLoop::~ClosedLoop() = default;

bool ClosedLoop::supply_tripped() const {
  return std::any_of(sections_.begin(), sections_.end(), [](const auto& s) { return s->supply.tripped(); });
}

void ClosedLoop::step() {
  for (int j = 0; j < plant_steps_per_cycle_; ++j) {
    if (j == 0) controller_cycle();
    if (j % plant_steps_per_fieldbus_ == 0) fieldbus_cycle();
    if (j % plant_steps_per_fieldbus_ == kCurrentRiseSteps) apply_currents();
    plant_->step();
    now_ns_ += step_ns_;
    sense();
  }
  count_contact();
}

void ClosedLoop::count_contact() {
  if (controller_.output().state != mf::control::ControllerState::kActive) return;
  const auto& truth = plant_->truth();
  contacts_.min_clearance_m = std::min(contacts_.min_clearance_m, truth.clearance_m);
  if (!truth.resting) {
    contacts_.ongoing_s = 0;
    return;
  }
  const double period_s = static_cast<double>(step_ns_ * plant_steps_per_cycle_) * 1e-9;
  if (contacts_.ongoing_s == 0) ++contacts_.touches;
  contacts_.ongoing_s += period_s;
  contacts_.total_s += period_s;
  contacts_.longest_s = std::max(contacts_.longest_s, contacts_.ongoing_s);
}

void ClosedLoop::run_for(double seconds) {
  const int64_t until = now_ns_ + static_cast<int64_t>(std::llround(seconds * 1e9));
  while (now_ns_ < until) step();
}

// The planner and the controller services' 1 kHz loops, one after the other as the reference would arrive.
void ClosedLoop::controller_cycle() {
  if (new_pose_) {
    planner_in_.pose_valid = false;
    mf::translate::pose_input(pose_msg_, planner_in_);
    if (planner_in_.pose_valid) last_pose_ns_ = now_ns_;
    mf::translate::pose_input(pose_msg_, controller_in_);
    new_pose_ = false;
  }
  planner_in_.pose_valid = have_pose_ && now_ns_ - last_pose_ns_ < mf::planner::kPoseFreshNs;
  mf::translate::to_reference(planner_.update(planner_in_), now_ns_, reference_msg_);
  mf::translate::reference_input(reference_msg_, controller_in_);
  for (auto& s : sections_)
    if (s->have_report)
      controller_.set_section_report(s->setup.section.section_id, mf::translate::section_report(s->report));
  const auto& out = controller_.update(controller_in_);
  for (int k = 0; k < out.section_count; ++k) {
    const auto& cmd = out.sections[k];
    if (!cmd.publish) continue;
    Section& s = *sections_[slot_of_id_[cmd.section_id]];
    mf::translate::to_coil_targets(out, cmd, s.setup.section.coil_count, mover_id_,
                                   pose_msg_.stamp().measured_ns(), now_ns_, s.targets);
    s.new_targets = true;
  }
  if (recording_) record();
}

// Every amplifier service's fieldbus cycle.
void ClosedLoop::fieldbus_cycle() {
  for (auto& sp : sections_) {
    Section& s = *sp;
    md::SectionInputs in;
    in.now_ns = now_ns_;
    in.new_targets = s.new_targets;
    in.target_a = s.targets.current_a().data();
    in.target_enable = s.targets.enable();
    in.target_cycle = s.targets.cycle();
    in.request_drives_on = std::exchange(s.request_on, false);
    in.request_self_test = std::exchange(s.request_self_test, false);
    s.new_targets = false;
    const auto& out = s.core.update(in, s.feedback.data());
    if (out.events.self_test_done) s.self_test_done = true;
    s.backend.cycle(out.commands.data(), s.feedback.data());
    const int drives = s.setup.section.drive_count();
    s.own_current_a = md::section_supply_current_a(s.feedback.data(), drives, s.bus_v, s.setup.section.ticks_per_a);
    const double partner_a = s.partner_slot >= 0 ? sections_[s.partner_slot]->own_current_a : 0.0;
    s.bus_v = s.supply.update(s.own_current_a + partner_a, s.setup.section.cycle_s);
    s.backend.set_bus_voltage(s.bus_v);
    for (int i = 0; i < s.setup.section.coil_count; ++i)
      s.physical_a[i] = static_cast<float>(s.backend.coil_current_a(i / 2, i % 2));
    if (++s.cycle % 2 == 0 || !s.have_report) {  // feedback at 1 kHz, as the amplifier service publishes it
      mf::translate::to_coil_feedback(s.setup.section, out, s.feedback.data(), s.cycle, now_ns_, now_ns_,
                                      s.own_current_a, true, s.report);
      s.have_report = true;
    }
  }
}

// The plant feels the currents that flow in the coils (not the fieldbus's 1 ms old report of them).
void ClosedLoop::apply_currents() {
  for (auto& s : sections_)
    plant_->set_section_currents(s->setup.section.section_id, s->physical_a.data(), s->setup.section.coil_count);
}

// The camera's and the lasers' datagrams, through the gateways' codecs and translations, into fusion.
void ClosedLoop::sense() {
  const auto& truth = plant_->truth();
  if (camera_) {
    camera_->observe(truth.time_s, truth.pose);
    mf::plant::CameraFrameOut f;
    while (camera_->deliver(truth.time_s, f)) {
      vicon_.frame_number = f.frame_number;
      vicon_.count = 1;
      mf::translate::to_vicon_object(f, mover_name_, vicon_.objects[0]);
      const size_t n = mf::sensing::encode_vicon(vicon_, datagram_.data(), datagram_.size());
      if (!n || mf::sensing::decode_vicon(datagram_.data(), n, decoded_) != mf::sensing::ViconError::kNone) continue;
      mf::translate::to_camera_frame(decoded_.objects[0], mover_id_, decoded_.frame_number, now_ns_, camera_msg_);
      fusion_.camera(camera_msg_.frame_number(), camera_msg_.stamp().measured_ns(), camera_msg_.valid(),
                     mf::translate::pose6(camera_msg_.pose_in_global()));
    }
  }
  if (laser_) {
    const auto& s = plant_->body().state();
    laser_->observe(truth.time_s, plant_->body().origin_of(s), s.mover_to_global.toRotationMatrix());
    mf::sensing::LaserDatagram d, back;
    while (laser_->deliver(truth.time_s, d)) {
      d.rig_id = static_cast<uint16_t>(inst_.sensors().laser().rig_id());
      const size_t n = mf::sensing::encode_laser(d, datagram_.data(), datagram_.size());
      if (!n || mf::sensing::decode_laser(datagram_.data(), n, back) != mf::sensing::LaserDecodeError::kNone) continue;
      mf::translate::to_laser_frame(back, mover_id_, laser_offsets_m_, now_ns_, laser_msg_);
      double h[8];
      bool valid[8];
      for (int k = 0; k < 8; ++k) {
        h[k] = laser_msg_.displacement_m()[k];
        valid[k] = laser_msg_.head_valid()[k];
      }
      fusion_.laser(laser_msg_.frame_number(), laser_msg_.stamp().measured_ns(), h, valid);
    }
  }
  if (const auto fused = fusion_.update(now_ns_)) {
    mf::translate::to_mover_pose(*fused, mover_id_, now_ns_, pose_msg_);
    have_pose_ = new_pose_ = true;
  }
}

void ClosedLoop::record() {
  const auto& out = controller_.output();
  const auto& truth = plant_->truth();
  Sample s;
  s.time_s = time_s();
  s.reference = mf::translate::pose6(reference_msg_.position_in_global());
  s.reference_velocity = mf::translate::axis6(reference_msg_.velocity_in_global());
  s.reference_used = out.reference_used;
  s.measured = out.measured;
  s.controlled = out.controlled;
  s.truth = truth.pose;
  s.effort = out.effort_p + out.effort_i + out.effort_d + out.effort_ff;
  s.feedforward = out.effort_ff;
  s.magnetic_wrench = truth.magnetic_wrench_in_global;
  s.active_coils = out.active.count;
  s.max_current_a = out.max_abs_current_a;
  s.saturated_coils = out.allocation.saturated;
  for (const auto& sec : sections_) {
    const double partner_a = sec->partner_slot >= 0 ? sections_[sec->partner_slot]->own_current_a : 0.0;
    s.supply_current_a = std::max(s.supply_current_a, sec->own_current_a + partner_a);
  }
  s.controller_state = static_cast<uint8_t>(out.state);
  s.touching = truth.resting;
  samples_.push_back(s);
}

std::string ClosedLoop::start_up(double timeout_s) {
  mf::control::StartupSequence seq;
  const int64_t until = now_ns_ + static_cast<int64_t>(timeout_s * 1e9);
  bool self_test_running = false;
  while (now_ns_ < until) {
    mf::control::StartupObservation o;
    o.now_ns = now_ns_;
    o.sections_total = section_count();
    for (const auto& s : sections_) {
      o.sections_reporting += s->have_report ? 1 : 0;
      bool all_on = s->have_report;
      for (int d = 0; d < s->setup.section.drive_count() && all_on; ++d)
        all_on = s->report.drive_state()[d] == mf::msg::DRIVE_OPERATION_ENABLED;
      o.sections_drives_enabled += all_on ? 1 : 0;
    }
    o.pose_and_reference = have_pose_;
    o.levitating = mf::control::steady_levitation(controller_.output());
    o.shut_off = controller_.output().state == mf::control::ControllerState::kShutOff;
    if (self_test_running) {
      if (std::all_of(sections_.begin(), sections_.end(), [](const auto& s) { return s->self_test_done; })) {
        self_test_running = false;
        int failed = 0;
        for (const auto& s : sections_) failed += s->core.self_test().failed();
        self_test_why_ = failed ? std::to_string(failed) + " drives failed the self-test" : "";
        seq.self_test_done(failed == 0, self_test_why_.c_str());
      }
    } else {
      switch (const auto action = seq.next(o)) {
        case mf::control::StartupAction::kRunSelfTest:
          seq.action_taken(action, now_ns_);
          if (run_self_test_) {
            for (auto& s : sections_) {
              s->self_test_done = false;
              s->request_self_test = true;
            }
            self_test_running = true;
          } else {
            seq.self_test_done(true, "");
          }
          break;
        case mf::control::StartupAction::kEnableDrives:
          seq.action_taken(action, now_ns_);
          for (auto& s : sections_) s->request_on = true;
          controller_.enable_drives();
          break;
        case mf::control::StartupAction::kEnableControl:
          if (controller_.enable_control().empty()) seq.action_taken(action, now_ns_);
          break;
        case mf::control::StartupAction::kEnableIntegrators:
          controller_.set_ki_enabled(true);
          seq.action_taken(action, now_ns_);
          return "";
        case mf::control::StartupAction::kFailed: return seq.failure();
        default: break;
      }
    }
    step();
  }
  return std::string("start-up did not finish within the timeout (at ") + seq.stage_name() + ")";
}

}  // namespace mf::harness
