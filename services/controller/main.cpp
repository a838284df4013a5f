// controller: one process per mover (issue 7). The common/control core at 1 kHz on its own thread, each cycle
// started by a new pose (common/realtime/sample_clock.hpp: at the latest a period after the last): the newest
// mf/pose and mf/reference, the sections' reports from mf/coil_feedback, targets on mf/coil_targets for the
// sections with active coils, mf/controller/status every cycle. Commands reach the 1 kHz thread through a mailbox
// it polls without waiting (common/realtime/mailbox.hpp); shut-offs and state changes leave it through atomics
// and a wake-up of the main thread, which posts the event and writes mf/controller/state. With
// controller.autostart, a sequencing thread runs the amplifier self-test, enables the drives, lifts the mover off
// and turns the integrators on.
#include <atomic>
#include <mutex>
#include <thread>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "coilsPubSubTypes.h"
#include "common/config/parameters.hpp"
#include "common/control/from_config.hpp"
#include "common/control/startup_sequence.hpp"
#include "common/dds/clock.hpp"
#include "common/dds/command_client.hpp"
#include "common/dds/latest_sample.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/realtime/loop_stats.hpp"
#include "common/realtime/mailbox.hpp"
#include "common/realtime/sample_clock.hpp"
#include "common/realtime/thread_policy.hpp"
#include "common/realtime/wakeup.hpp"
#include "common/service/runtime.hpp"
#include "common/translate/controller.hpp"
#include "controllerPubSubTypes.h"
#include "posePubSubTypes.h"
#include "referencePubSubTypes.h"

namespace mc = mf::control;

namespace {

// An operation on the core that the 1 kHz thread carries out; the asking thread waits for its verdict (empty:
// done, else why not).
struct Request {
  enum Kind { kEnableDrives, kDisableDrives, kEnableControl, kDisableControl, kLand, kKi, kReset, kGain, kEstimator } kind;
  bool on = false;
  std::string gain;
  int axis = 0;
  double value = 0;
};

struct SectionInfo {
  int id = 0;
  int coils = 0;
  int drives = 0;
};

class ControllerService {
 public:
  ControllerService(mf::service::Runtime& rt, int mover_index)
      : rt_(rt),
        inst_(rt.installation()),
        mover_id_(static_cast<uint16_t>(inst_.movers(mover_index).id())),
        model_(mf::magnetics::HarmonicModel::load(mf::magnetics::default_harmonic_model_path())),
        map_(mf::stator::CoilMap::from_config(inst_.stator())),
        pose_filter_(mf::dds::mover_filter(mf::dds::kPoseTopic, mover_id_)),
        reference_filter_(mf::dds::mover_filter(mf::dds::kReferenceTopic, mover_id_)),
        poses_(rt.participant(), mf::dds::kPoseTopic, &rt.events(), &pose_filter_, [this] { pose_arrived_.post(); }),
        references_(rt.participant(), mf::dds::kReferenceTopic, &rt.events(), &reference_filter_),
        feedback_(rt.participant(), mf::dds::kSectionReportsTopic, &rt.events(), &report_filter_),
        targets_(rt.participant(), mf::dds::kCoilTargetsTopic, &rt.events()),
        status_(rt.participant(), mf::dds::kControllerStatusTopic, &rt.events()),
        state_writer_(rt.participant(), mf::dds::kControllerStateTopic, &rt.events()),
        loop_stats_(rt.loop_stats("cycle", 1.0 / inst_.controller().rate_hz())) {
    core_.configure(mc::controller_settings(inst_, mover_index), &model_, &map_);
    for (const auto& s : inst_.stator().sections()) {
      const int coils = static_cast<int>(s.rows() * s.cols());
      sections_.push_back({static_cast<int>(s.id()), coils, (coils + 1) / 2});
    }
    slot_of_.assign(1024, -1);
    for (size_t k = 0; k < sections_.size(); ++k) slot_of_[sections_[k].id] = static_cast<int>(k);
    seen_ = std::make_unique<std::atomic<bool>[]>(sections_.size());
    drives_on_ = std::make_unique<std::atomic<bool>[]>(sections_.size());
  }

  int run() {
    rt_.on_command([this](const mf::msg::Command& c) { return on_command(c); });
    std::thread loop([this] { realtime_loop(); });
    std::thread sequencer;
    if (inst_.controller().autostart()) sequencer = std::thread([this] { startup(); });
    rt_.set_state(mf::service::Lifecycle::kActive,
                  fmt::format("mover {}: {} coils in {} sections, estimator {}", mover_id_, map_.coils().size(),
                              sections_.size(), core_.settings().estimator_enabled ? "on" : "off"));
    publish_state();
    int64_t last_gap_log = 0;
    // Woken by the 1 kHz thread when the state changed or the mover shut off, else every 100 ms.
    while (!rt_.stop_requested()) {
      news_.wait_for(std::chrono::milliseconds(100));
      report_shutoff();
      publish_state();
      const int64_t now = mf::dds::monotonic_ns();
      if (now - last_gap_log > 1'000'000'000 && worst_gap_.load() >= 3) {
        spdlog::warn("the pose went {} controller cycles without a new frame (a stale shut-off comes at {})",
                     worst_gap_.exchange(0), core_.settings().safety.stale_cycles);
        last_gap_log = now;
      }
    }
    loop.join();
    if (sequencer.joinable()) sequencer.join();
    report_shutoff();
    publish_state();
    return 0;
  }

 private:
  // ---- commands (command thread) -----------------------------------------------------------------------------
  std::string ask(Request& req) {
    const auto verdict = mailbox_.ask(req, std::chrono::seconds(1));
    return verdict ? *verdict : "the controller's 1 kHz loop did not take the command within 1 s";
  }
  std::string ask(Request::Kind kind, bool on = false) {
    Request r;
    r.kind = kind;
    r.on = on;
    return ask(r);
  }

  std::vector<mf::dds::CommandAnswer> to_amplifiers(mf::msg::CommandKind kind, std::chrono::milliseconds timeout) {
    std::lock_guard lock(client_mutex_);
    if (!client_) client_ = std::make_unique<mf::dds::CommandClient>(rt_.participant());
    mf::dds::CommandRequest r;
    r.target_service = "amplifier";
    r.kind = kind;
    return client_->send(r, static_cast<int>(sections_.size()), timeout);
  }

  static mf::service::CommandResult result(const std::string& why, const std::string& done) {
    return why.empty() ? mf::service::CommandResult{true, done} : mf::service::CommandResult{false, why};
  }

  mf::service::CommandResult on_command(const mf::msg::Command& c) {
    if (c.mover_id() >= 0 && c.mover_id() != mover_id_) return {false, "not this mover"};
    const std::string text = c.text().to_string();
    switch (c.kind()) {
      case mf::msg::CMD_DRIVER_ENABLE: {
        const auto answers = to_amplifiers(mf::msg::CMD_DRIVER_ENABLE, std::chrono::seconds(3));
        if (answers.size() < sections_.size())
          return {false, fmt::format("{} of {} amplifiers answered", answers.size(), sections_.size())};
        return result(ask(Request::kEnableDrives), "drives enabled");
      }
      case mf::msg::CMD_DRIVER_DISABLE:
        if (state_ == static_cast<int>(mc::ControllerState::kActive))
          return {false, "the mover levitates and drives off would drop it: ctl land first"};
        ask(Request::kDisableDrives);
        to_amplifiers(mf::msg::CMD_DRIVER_DISABLE, std::chrono::seconds(3));
        return {true, "drives disabled"};
      case mf::msg::CMD_CONTROL_ENABLE: return result(ask(Request::kEnableControl), "levitating");
      case mf::msg::CMD_CONTROL_DISABLE: return result(ask(Request::kDisableControl), "control disabled: 0 A");
      case mf::msg::CMD_LAND: return land();
      case mf::msg::CMD_GET_PARAMETER: {
        if (text.rfind("controller.", 0) != 0) return {false, "the controller answers controller.* parameters"};
        std::string value;
        if (auto why = mf::config::get_parameter(inst_, text, value); !why.empty()) return {false, why};
        return {true, value + " (running)"};
      }
      case mf::msg::CMD_KI_TOGGLE: {
        const bool on = text != "off";
        return result(ask(Request::kKi, on), on ? "integrators on in every axis" : "integrators off except z");
      }
      case mf::msg::CMD_RESET: return result(ask(Request::kReset), "shut-off reset");
      case mf::msg::CMD_SET_PARAMETER: return set_parameter(text, c.values()[0]);
      default: return {false, "the controller does not handle this command"};
    }
  }

  // A controlled landing (Controller::land): answered once the mover rests at 0 A, the drives still on.
  mf::service::CommandResult land() {
    if (state_ != static_cast<int>(mc::ControllerState::kActive)) return {true, "not levitating: nothing to land"};
    if (auto why = ask(Request::kLand); !why.empty()) return {false, why};
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(8);
    while (state_ == static_cast<int>(mc::ControllerState::kActive) && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (state_ == static_cast<int>(mc::ControllerState::kShutOff))
      return {false, "shut off while landing (ctl events says why)"};
    if (state_ == static_cast<int>(mc::ControllerState::kActive)) return {false, "still levitating 8 s after the landing began"};
    return {true, "landed: the mover rests, 0 A, drives on"};
  }

  mf::service::CommandResult set_parameter(const std::string& path, double value) {
    // controller.gains.kp.x etc.: within the installation's bounds and the allowed change factors.
    static const char* kAxes[] = {"x", "y", "z", "alpha", "beta", "gamma"};
    Request r;
    mf::config::Installation copy = inst_;
    if (path == "controller.estimator.enabled") {
      r.kind = Request::kEstimator;
      r.on = value != 0;
      if (auto why = mf::config::set_parameter(copy, path, value); !why.empty()) return {false, why};
      const auto done = result(ask(r), value != 0 ? "state estimator on" : "state estimator off");
      if (done.accepted) inst_ = copy;  // what ctl get answers
      return done;
    }
    const std::string prefix = "controller.gains.";
    if (path.rfind(prefix, 0) != 0) return {false, "the controller sets controller.gains.* and controller.estimator.enabled"};
    if (auto why = mf::config::set_parameter(copy, path, value); !why.empty()) return {false, why};
    const std::string rest = path.substr(prefix.size());  // "kp.x"
    const auto dot = rest.find('.');
    r.kind = Request::kGain;
    r.gain = rest.substr(0, dot);
    r.axis = -1;
    for (int a = 0; a < 6; ++a)
      if (dot != std::string::npos && rest.substr(dot + 1) == kAxes[a]) r.axis = a;
    r.value = value;
    const auto done = result(ask(r), fmt::format("{} = {:g}", path, value));
    if (done.accepted) inst_ = copy;
    return done;
  }

  // On the 1 kHz thread, between two cycles. A command's verdict text is the one allocation a cycle may make.
  std::string apply(Request& r) {
    std::string v;
    switch (r.kind) {
      case Request::kEnableDrives: v = core_.enable_drives(); break;
      case Request::kDisableDrives: v = core_.disable_drives(); break;
      case Request::kEnableControl: v = core_.enable_control(); break;
      case Request::kDisableControl: v = core_.disable_control(); break;
      case Request::kLand: v = core_.land(); break;
      case Request::kKi: v = core_.set_ki_enabled(r.on); break;
      case Request::kReset: v = core_.reset(); break;
      case Request::kGain: v = core_.set_gain(r.gain, r.axis, r.value); break;
      case Request::kEstimator: core_.set_estimator_enabled(r.on); break;
    }
    return v;
  }

  // ---- the 1 kHz loop ----------------------------------------------------------------------------------------
  // Waits for this mover's next pose until the cycle is due (sample_clock.hpp); true if one came. The receive
  // thread hands the pose over and wakes this one (common/dds/latest_sample.hpp).
  bool wait_for_pose(mf::realtime::SampleClock& clock, mc::ControllerInputs& in, int64_t& pose_ns, int64_t& due_ns) {
    while (true) {
      if (poses_.take(pose_msg_)) {
        mf::translate::pose_input(pose_msg_, in);
        pose_ns = pose_msg_.stamp().measured_ns();
        // When fusion handed it to DDS, on this loop's clock (the hosts of one floor share their wall clock).
        due_ns = mf::dds::monotonic_ns() - (mf::dds::wall_ns() - pose_msg_.stamp().published_ns());
        have_pose_ = true;
        // A frame that came early (a late one's successor, Fig. 4.3) waits for the cycle's spacing.
        if (clock.earliest_ns() > mf::dds::monotonic_ns()) {
          const timespec until{static_cast<time_t>(clock.earliest_ns() / 1'000'000'000),
                               static_cast<long>(clock.earliest_ns() % 1'000'000'000)};
          clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr);
        }
        return true;
      }
      const int64_t left = clock.latest_ns() - mf::dds::monotonic_ns();
      if (left <= 0 || !pose_arrived_.wait_for(std::chrono::nanoseconds(left))) return false;
    }
  }

  void take_inputs(mc::ControllerInputs& in) {
    if (references_.take(reference_msg_)) {
      mf::translate::reference_input(reference_msg_, in);
      have_reference_ = true;
    }
    while (feedback_.take(feedback_msg_)) {
      const int id = feedback_msg_.section_id();
      const int slot = id < static_cast<int>(slot_of_.size()) ? slot_of_[id] : -1;
      if (slot < 0) continue;
      seen_[slot] = true;
      bool all_on = feedback_msg_.drive_count() >= sections_[slot].drives;
      for (int d = 0; d < sections_[slot].drives && all_on; ++d)
        all_on = feedback_msg_.drive_state()[d] == mf::msg::DRIVE_OPERATION_ENABLED;
      drives_on_[slot] = all_on;
      core_.set_section_report(id, mf::translate::section_report(feedback_msg_), all_on);
    }
  }

  void publish_targets(const mc::ControllerOutputs& out, int64_t pose_ns, mf::msg::CoilTargets& targets) {
    const int64_t now = mf::dds::wall_ns();
    for (int k = 0; k < out.section_count; ++k) {
      const mc::SectionCommand& s = out.sections[k];
      if (!s.publish) continue;
      mf::translate::to_coil_targets(out, s, sections_[slot_of_[s.section_id]].coils, mover_id_, pose_ns, now, targets);
      targets_.write(targets);
    }
  }

  void realtime_loop() {
    spdlog::info("1 kHz thread: {}",
                 mf::realtime::ThreadPolicy::instance().enter("mf-control", mf::realtime::ThreadClass::kLoop).text());
    mf::realtime::ThreadPolicy::prefault_stack();
    // A section the mover has left stops getting targets by design: its writer-side deadline misses are no news.
    targets_.set_deadline_events(false);
    const int64_t period_ns = static_cast<int64_t>(core_.settings().period_s * 1e9);
    mf::realtime::SampleClock clock(period_ns, period_ns / 2, mf::dds::monotonic_ns());
    mc::ControllerInputs in;
    int64_t pose_ns = 0, due_ns = 0, last_pose_mono = mf::dds::monotonic_ns();
    mf::msg::CoilTargets targets;
    mf::msg::ControllerStatus status;
    while (!rt_.stop_requested()) {
      const bool new_frame = wait_for_pose(clock, in, pose_ns, due_ns);
      const int64_t t0 = mf::dds::monotonic_ns();
      loop_stats_.record(clock.start(t0, new_frame, due_ns), clock.last_overran());
      if (new_frame) {
        // The longest pose gap while it levitates (before, the sensors may still be starting).
        if (lifted_) loop_stats_.record_input_gap(t0 - last_pose_mono);
        last_pose_mono = t0;
      }
      mailbox_.poll([this](Request& r) { return apply(r); });
      take_inputs(in);
      note_pose_gap(new_frame);
      const mc::ControllerOutputs& out = core_.update(in);
      const int64_t t1 = mf::dds::monotonic_ns();
      publish_targets(out, pose_ns, targets);
      mf::translate::CycleTiming timing{pose_ns, static_cast<uint32_t>(t1 - t0), static_cast<uint32_t>(clock.overruns())};
      mf::translate::to_controller_status(out, mover_id_, core_.settings().estimator_enabled, timing, mf::dds::wall_ns(),
                                          status);
      status_.write(status);
      publish_observations(out);
    }
    // Stopping: release every section it drove (0 A, enable low) rather than leave them to their fail-safe.
    core_.disable_control();
    for (int i = 0; i < 4; ++i) {
      publish_targets(core_.update(in), pose_ns, targets);
      std::this_thread::sleep_for(std::chrono::nanoseconds(period_ns));
    }
  }

  // How many cycles at most went by without a new frame: handed to the main thread, which logs it.
  void note_pose_gap(bool new_frame) {
    if (new_frame) {
      if (gap_cycles_ > worst_gap_.load()) worst_gap_ = gap_cycles_;
      gap_cycles_ = 0;
    } else {
      ++gap_cycles_;
    }
  }

  void publish_observations(const mc::ControllerOutputs& out) {
    state_ = static_cast<int>(out.state);
    // Fresh: a frame within the last 10 cycles, half the stale shut-off's 20 (a camera frame comes every 4), so that
    // the start-up waits for a pose that arrives steadily (StartupTimeouts::pose_steady_s).
    pose_and_reference_ = have_pose_ && have_reference_ && gap_cycles_ < 10;
    levitating_ = mc::steady_levitation(out);
    bool news = false;
    if (out.shutoff_now) {
      shutoff_reason_ = static_cast<int>(out.shutoff);
      shutoff_section_ = out.shutoff_section;
      shutoff_value_ = out.shutoff_value;
      shutoff_pending_ = true;
      news = true;
    }
    // Levitating, for mf/controller/state: active and steady once since it went active, so that the tracking error
    // of a fast motion does not make it flap.
    lifted_ = out.state == mc::ControllerState::kActive && (lifted_ || levitating_);
    const auto view = mf::translate::controller_state_view(out, lifted_);
    if (!(view == loop_view_)) {
      loop_view_ = view;
      view_.store(mf::translate::pack(view));
      news = true;
    }
    if (news) news_.post();
  }

  // mf/controller/state when it changed (main thread).
  void publish_state() {
    const auto view = mf::translate::unpack(view_.load());
    if (published_view_ && *published_view_ == view) return;
    published_view_ = view;
    mf::msg::ControllerState msg;
    const int64_t now = mf::dds::wall_ns();
    mf::translate::to_controller_state(view, mover_id_, now, now, msg);
    state_writer_.write(msg);
  }

  // ---- off the 1 kHz thread ------------------------------------------------------------------------------------
  void report_shutoff() {
    if (!shutoff_pending_.exchange(false)) return;
    const auto reason = static_cast<mc::Shutoff>(shutoff_reason_.load());
    mf::dds::EventRecord e;
    e.severity = mf::dds::EventSeverity::kError;
    e.kind = mf::dds::EventKind::kShutoff;
    e.mover_id = mover_id_;
    e.section_id = shutoff_section_;
    e.text = fmt::format("mover {} shut off, every coil at 0 A: {}", mover_id_, mc::shutoff_name(reason));
    if (const auto detail = mc::shutoff_detail(reason, shutoff_value_.load(), shutoff_section_.load()); !detail.empty())
      e.text += " (" + detail + ")";
    e.text += "; reset to levitate again";
    spdlog::error("{}", e.text);
    rt_.events().post(e);
  }

  void startup() {
    mc::StartupSequence seq;
    std::string last_stage;
    while (!rt_.stop_requested()) {
      mc::StartupObservation o;
      o.now_ns = mf::dds::monotonic_ns();
      o.sections_total = static_cast<int>(sections_.size());
      for (size_t k = 0; k < sections_.size(); ++k) {
        o.sections_reporting += seen_[k] ? 1 : 0;
        o.sections_drives_enabled += drives_on_[k] ? 1 : 0;
      }
      o.pose_and_reference = pose_and_reference_;
      o.levitating = levitating_;
      o.shut_off = state_ == static_cast<int>(mc::ControllerState::kShutOff);
      const auto action = seq.next(o);
      if (seq.stage_name() != last_stage) {
        last_stage = seq.stage_name();
        spdlog::info("start-up: {}", last_stage);
      }
      switch (action) {
        case mc::StartupAction::kRunSelfTest: {
          seq.action_taken(action, o.now_ns);
          const auto answers = to_amplifiers(mf::msg::CMD_SELF_TEST, std::chrono::seconds(20));
          std::string failures;
          for (const auto& a : answers)
            if (!a.accepted) failures += a.responder + ": " + a.message + "; ";
          if (answers.size() < sections_.size()) failures += fmt::format("{} of {} amplifiers answered", answers.size(), sections_.size());
          failure_text_ = failures;
          seq.self_test_done(failures.empty(), failure_text_.c_str());
          if (failures.empty()) spdlog::info("start-up: the self-test passed on all {} sections", sections_.size());
          break;
        }
        case mc::StartupAction::kEnableDrives: {
          seq.action_taken(action, o.now_ns);
          to_amplifiers(mf::msg::CMD_DRIVER_ENABLE, std::chrono::seconds(3));
          if (auto why = ask(Request::kEnableDrives); !why.empty()) spdlog::warn("start-up: {}", why);
          break;
        }
        case mc::StartupAction::kEnableControl:
          if (auto why = ask(Request::kEnableControl); !why.empty()) {
            spdlog::warn("start-up: {}", why);
            break;
          }
          seq.action_taken(action, o.now_ns);
          break;
        case mc::StartupAction::kEnableIntegrators:
          ask(Request::kKi, true);
          seq.action_taken(action, o.now_ns);
          spdlog::info("start-up: levitating; integrators on in every axis");
          return;
        case mc::StartupAction::kFailed: {
          mf::dds::EventRecord e;
          e.severity = mf::dds::EventSeverity::kError;
          e.kind = mf::dds::EventKind::kFault;
          e.mover_id = mover_id_;
          e.text = fmt::format("start-up of mover {} stopped: {}{}", mover_id_, seq.failure(), unreported_sections());
          spdlog::error("{}", e.text);
          rt_.events().post(e);
          return;
        }
        default: break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

  // Which sections sent no report, and how many amplifiers' feedback writers the reader matched: a section that
  // never matched was not discovered; one that matched and sent nothing is silent on the transport.
  std::string unreported_sections() const {
    std::vector<int> silent;
    for (size_t k = 0; k < sections_.size(); ++k)
      if (!seen_[k]) silent.push_back(sections_[k].id);
    if (silent.empty()) return "";
    return fmt::format(" (no report from section {}; mf/coil_feedback's reader matched {} writers of {} sections)",
                       fmt::join(silent, ", "), feedback_.matched(), sections_.size());
  }

  mf::service::Runtime& rt_;
  mf::config::Installation inst_;
  uint16_t mover_id_;
  mf::magnetics::HarmonicModel model_;
  mf::stator::CoilMap map_;
  mc::Controller core_;
  std::vector<SectionInfo> sections_;
  std::vector<int> slot_of_;
  // The sections' reports only (a state change, or every 10 ms): not their 1 kHz currents, which are the plant's.
  const mf::dds::ContentFilter report_filter_ = mf::dds::section_report_filter(mf::dds::kCoilFeedbackTopic);
  mf::realtime::Wakeup pose_arrived_;  // before its reader, whose receive thread posts it
  mf::dds::ContentFilter pose_filter_, reference_filter_;
  mf::dds::LatestSample<mf::msg::MoverPosePubSubType> poses_;
  mf::dds::LatestSample<mf::msg::ReferencePubSubType> references_;
  mf::dds::Reader<mf::msg::CoilFeedbackPubSubType> feedback_;
  mf::dds::Writer<mf::msg::CoilTargetsPubSubType> targets_;
  mf::dds::Writer<mf::msg::ControllerStatusPubSubType> status_;
  mf::dds::Writer<mf::msg::ControllerStatePubSubType> state_writer_;
  mf::realtime::LoopStats& loop_stats_;
  mf::msg::MoverPose pose_msg_;
  mf::msg::Reference reference_msg_;
  mf::msg::CoilFeedback feedback_msg_;
  bool have_pose_ = false, have_reference_ = false;
  mf::realtime::Mailbox<Request, std::string> mailbox_;
  mf::realtime::Wakeup news_;
  mf::translate::ControllerStateView loop_view_;               // 1 kHz thread
  bool lifted_ = false;                                        // 1 kHz thread
  std::atomic<uint64_t> view_{mf::translate::pack({})};                       // to the main thread, packed
  std::optional<mf::translate::ControllerStateView> published_view_;  // main thread
  std::mutex client_mutex_;
  std::unique_ptr<mf::dds::CommandClient> client_;
  std::unique_ptr<std::atomic<bool>[]> seen_, drives_on_;
  std::atomic<int> state_{0};
  std::atomic<bool> pose_and_reference_{false}, levitating_{false}, shutoff_pending_{false};
  std::atomic<int> shutoff_reason_{0}, shutoff_section_{-1};
  std::atomic<double> shutoff_value_{0};
  std::string failure_text_;
  int gap_cycles_ = 0;
  std::atomic<int> worst_gap_{0};
};

}  // namespace

int main(int argc, char** argv) { return mf::service::main_per_mover<ControllerService>(argc, argv, "controller"); }
