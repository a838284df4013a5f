// amplifier: one process per stator section, meant for the rack PC beside it (thesis §3.2-3.4). Takes the
// section's coil targets from DDS (a ContentFilteredTopic on section_id), drives them through the section backend
// at the fieldbus rate (2 kHz), publishes mf/coil_feedback, and keeps the section safe: the fail-safe of
// common/drive/section_controller when targets or the controller go away, clamps, faults, the self-test.
// Backend here: the simulation (common/drive/sim_backend); an EtherCAT master implements the same seam.
#include <time.h>

#include <atomic>
#include <mutex>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "coilsPubSubTypes.h"
#include "common/dds/clock.hpp"
#include "common/dds/latest_sample.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/drive/command_guard.hpp"
#include "common/drive/feedback_schedule.hpp"
#include "common/drive/from_config.hpp"
#include "common/realtime/periodic_timer.hpp"
#include "common/realtime/thread_policy.hpp"
#include "common/realtime/wakeup.hpp"
#include "common/realtime/triple_buffer.hpp"
#include "common/service/runtime.hpp"
#include "common/translate/amplifier.hpp"
#include "controllerPubSubTypes.h"

namespace md = mf::drive;

namespace {

using md::SectionSetup;

class AmplifierService {
 public:
  AmplifierService(mf::service::Runtime& rt, const SectionSetup& s)
      : rt_(rt),
        setup_(s),
        backend_(s.backend),
        filter_(mf::dds::section_filter(mf::dds::kCoilTargetsTopic, static_cast<unsigned>(s.section.section_id))),
        targets_(rt.participant(), mf::dds::kCoilTargetsTopic, &rt.events(), &filter_, [this] { wake_if_resting(); }),
        controller_(rt.participant(), mf::dds::kControllerStateTopic, nullptr),
        feedback_(rt.participant(), mf::dds::kCoilFeedbackTopic, &rt.events()),
        loop_stats_(rt.loop_stats("fieldbus", s.section.cycle_s)) {
    section_.configure(s.section);
    supply_.configure(s.supply);
    if (s.partner >= 0) {
      partner_filter_ = mf::dds::section_filter(mf::dds::kCoilFeedbackTopic, static_cast<unsigned>(s.partner));
      partner_.emplace(rt.participant(), mf::dds::kCoilFeedbackTopic, nullptr, &*partner_filter_);
    }
  }

  int run() {
    rt_.on_command([this](const mf::msg::Command& c) { return on_command(c); });
    std::thread publish([this] { publish_loop(); });
    std::thread loop([this] { realtime_loop(); });
    rt_.set_state(mf::service::Lifecycle::kActive,
                  fmt::format("section {}: {} coils, {} drives", setup_.section.section_id, setup_.section.coil_count,
                              setup_.section.drive_count()));
    // Woken by the fieldbus thread when it has something to tell (a state change, an event), else every 100 ms.
    while (!rt_.stop_requested()) {
      news_.wait_for(std::chrono::milliseconds(100));
      report_events();
      log_state_change();
    }
    loop.join();
    publish.join();
    report_events();
    return 0;
  }

  // A resting section's fieldbus sleeps up to the backend's idle cycle: targets (on the receive thread) and commands
  // wake it. Sequentially consistent with the fieldbus's own check before it sleeps (rest()).
  void wake_if_resting() {
    if (resting_.load()) wake_.post();
  }
  bool requests_pending() const { return drives_on_ || drives_off_ || fault_reset_ || self_test_ || inject_pending_; }

  // The fieldbus of a resting section (FeedbackSchedule::resting) on a backend that allows it: sleeps up to
  // idle_cycle_s unless something came since it looked. Returns the time slept, ns.
  int64_t rest(uint64_t targets_seen) {
    const int64_t start = mf::dds::monotonic_ns();
    resting_ = true;
    // Until the next point of the idle cycle's grid (with the other sections' on this host).
    const int64_t idle_ns = static_cast<int64_t>(backend_.idle_cycle_s() * 1e9);
    const int64_t until_ns = mf::realtime::next_grid_point(start + 1, idle_ns);
    if (targets_.received() == targets_seen && !requests_pending())
      wake_.wait_for(std::chrono::nanoseconds(until_ns - start));
    resting_ = false;
    wake_.drain();
    return mf::dds::monotonic_ns() - start;
  }

  // The controller's liveliness, as its mf/controller/state writer's automatic liveliness tells it.
  bool controller_alive() const {
    const auto live = controller_.health();
    return (live.liveliness_lost == 0 && live.liveliness_regained == 0) || live.liveliness_regained > live.liveliness_lost;
  }

  // DDS out, on its own thread (the fieldbus's DDS half): whatever feedback the fieldbus thread last handed over.
  void publish_loop() {
    mf::realtime::ThreadPolicy::instance().enter("mf-feedback", mf::realtime::ThreadClass::kLoop);
    mf::msg::CoilFeedback msg;
    while (!rt_.stop_requested()) {
      // Woken by the fieldbus thread (a semaphore post never blocks it), or every 10 ms to notice a stop.
      outbox_ready_.wait_for(std::chrono::milliseconds(10));
      if (!outbox_.take(msg)) continue;
      // A report the fieldbus made since the last write rides on this sample, should a newer one have replaced it.
      if (report_pending_.exchange(false)) msg.report(true);
      feedback_.write(msg);
    }
  }

 private:
  mf::service::CommandResult on_command(const mf::msg::Command& c) {
    if (c.section_id() >= 0 && c.section_id() != setup_.section.section_id) return {false, "not this section"};
    if (const auto why = guard_.refusal(section_command(c.kind()), setup_.section.section_id); !why.empty()) {
      spdlog::warn("{}", why);
      return {false, why};
    }
    switch (c.kind()) {
      case mf::msg::CMD_DRIVER_ENABLE:
        drives_on_ = true;
        wake_if_resting();
        return {true, "drives enabling"};
      case mf::msg::CMD_DRIVER_DISABLE:
        drives_off_ = true;
        wake_if_resting();
        return {true, "drives disabled"};
      case mf::msg::CMD_RESET:
        fault_reset_ = true;
        wake_if_resting();
        return {true, "fault reset"};
      case mf::msg::CMD_SELF_TEST: {
        self_test_done_ = false;
        self_test_ = true;
        wake_if_resting();
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (!self_test_done_ && std::chrono::steady_clock::now() < until)
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
        if (!self_test_done_) return {false, "the self-test did not finish within 10 s"};
        return self_test_summary();
      }
      case mf::msg::CMD_SIM_FAULT: {
        const auto text = c.text().to_string();
        const auto space = text.find(' ');
        const int drive = std::atoi(text.c_str());
        const auto fault = space == std::string::npos ? md::InjectedFault::kNone : md::parse_injected_fault(text.substr(space + 1));
        if (fault == md::InjectedFault::kNone || drive < 0 || drive >= setup_.section.drive_count())
          return {false, "sim fault: DRIVE open-output1|open-output2|swapped-outputs|never-enables|lost-communication"};
        {
          std::lock_guard lock(inject_mutex_);
          inject_drive_ = drive;
          inject_fault_ = fault;
        }
        inject_pending_ = true;
        wake_if_resting();
        return {true, "injected"};
      }
      default: return {false, "the amplifier does not handle this command"};
    }
  }

  static md::SectionCommand section_command(mf::msg::CommandKind kind) {
    switch (kind) {
      case mf::msg::CMD_DRIVER_DISABLE: return md::SectionCommand::kDrivesOff;
      case mf::msg::CMD_RESET: return md::SectionCommand::kFaultReset;
      case mf::msg::CMD_SELF_TEST: return md::SectionCommand::kSelfTest;
      case mf::msg::CMD_SIM_FAULT: return md::SectionCommand::kInjectFault;
      case mf::msg::CMD_DRIVER_ENABLE: return md::SectionCommand::kDrivesOn;
      default: return md::SectionCommand::kOther;
    }
  }

  mf::service::CommandResult self_test_summary() {
    const auto& t = section_.self_test();
    std::string failures;
    for (int d = 0; d < t.drive_count(); ++d)
      if (!t.verdict(d).passed) failures += fmt::format("{}drive {}: {}", failures.empty() ? "" : "; ", d, t.verdict(d).reason);
    spdlog::info("self-test of section {}: {} of {} drives passed{}{}", setup_.section.section_id,
                 t.drive_count() - t.failed(), t.drive_count(), failures.empty() ? "" : ": ", failures);
    if (t.failed() == 0) return {true, fmt::format("all {} drives passed", t.drive_count())};
    return {false, fmt::format("{} of {} drives failed: {}", t.failed(), t.drive_count(), failures)};
  }

  void realtime_loop() {
    spdlog::info("fieldbus thread: {}",
                 mf::realtime::ThreadPolicy::instance().enter("mf-fieldbus", mf::realtime::ThreadClass::kLoop).text());
    mf::realtime::ThreadPolicy::prefault_stack();
    const auto period_ns = static_cast<int64_t>(setup_.section.cycle_s * 1e9);
    const int drives = setup_.section.drive_count();
    std::array<md::DriveFeedback, md::kMaxDrives> fb{};
    mf::msg::CoilTargets targets;
    double own_current = 0, bus = setup_.supply.voltage_v;
    uint64_t cycle = 0;
    int published_state = -1;
    int64_t last_targets_ns = 0;
    mf::msg::CoilFeedback partner_msg;
    md::FeedbackSchedule schedule;
    mf::realtime::PeriodicTimer timer(period_ns);
    double cycle_s = setup_.section.cycle_s;  // since the last cycle: longer after a rest
    while (!rt_.stop_requested()) {
      md::SectionInputs in;
      in.now_ns = mf::dds::monotonic_ns();
      const uint64_t targets_seen = targets_.received();
      in.new_targets = targets_.take(targets);  // never waits: the receive thread filled it
      in.target_a = targets.current_a().data();
      in.target_enable = targets.enable();
      in.target_cycle = targets.cycle();
      in.controller_alive = controller_alive();
      if (partner_ && partner_->take(partner_msg)) partner_current_ = partner_msg.supply_current_a();
      in.request_drives_on = drives_on_.exchange(false);
      in.request_drives_off = drives_off_.exchange(false);
      in.request_fault_reset = fault_reset_.exchange(false);
      in.request_self_test = self_test_.exchange(false);
      if (in.request_fault_reset) supply_.reset();  // the operator resets the supply with the drives
      if (inject_mutex_.try_lock()) {
        if (inject_drive_ >= 0) backend_.inject(inject_drive_, inject_fault_);
        inject_drive_ = -1;
        inject_pending_ = false;
        inject_mutex_.unlock();
      }
      // The longest wait between two targets while the section follows them (an idle section expects none).
      if (in.new_targets) {
        if (published_state == static_cast<int>(md::SectionState::kActive)) loop_stats_.record_input_gap(in.now_ns - last_targets_ns);
        last_targets_ns = in.now_ns;
      }
      const auto& out = section_.update(in, fb.data());
      // Targets are expected only while the section follows them: an idle or released section misses no deadline.
      targets_.reader().set_deadline_events(out.state == md::SectionState::kActive);
      const int64_t sent_ns = mf::dds::wall_ns();
      backend_.cycle(out.commands.data(), fb.data());
      // The supply (simulated with the drives): this section's draw plus its partner's.
      own_current = md::section_supply_current_a(fb.data(), drives, bus, setup_.section.ticks_per_a);
      bus = supply_.update(own_current + partner_current_, cycle_s);
      backend_.set_bus_voltage(bus);
      // Feedback at 1 kHz while current flows (every other cycle), only the section reports while it rests, a state
      // change at once (common/drive/feedback_schedule.hpp).
      const auto decision = schedule.next(++cycle, in.now_ns, out, fb.data(), drives, setup_.section.ticks_per_a);
      guard_.set_carrying(schedule.carrying());
      if (decision.publish) {
        mf::translate::to_coil_feedback(setup_.section, out, fb.data(), cycle, sent_ns, mf::dds::wall_ns(), own_current,
                                        decision.report, outbox_.write_slot());
        if (decision.report) report_pending_ = true;
        outbox_.publish();
        outbox_ready_.post();
        published_state = static_cast<int>(out.state);
      }
      if (collect_events(out.events, out.state)) news_.post();
      if (backend_.idle_cycle_s() > 0 && schedule.resting()) {
        const int64_t slept = rest(targets_seen);
        cycle_s = std::min(static_cast<double>(slept) * 1e-9, backend_.idle_cycle_s()) + setup_.section.cycle_s;
        timer.anchor();  // the bus clock starts again from here
        continue;
      }
      cycle_s = setup_.section.cycle_s;
      timer.wait_next();
      loop_stats_.record(timer.lateness_ns(), timer.lateness_ns() >= period_ns);
    }
  }

  // The fieldbus thread only raises flags; report_events() (the main thread) turns them into mf/events. True when
  // there is news for the main thread.
  bool collect_events(const md::SectionEvents& e, md::SectionState state) {
    const bool news = e.failsafe_deadline || e.failsafe_liveliness || e.resumed || e.fault || e.non_finite ||
                      e.self_test_done || static_cast<int>(state) != state_.load(std::memory_order_relaxed);
    if (e.failsafe_deadline) ev_deadline_ = true;
    if (e.failsafe_liveliness) ev_liveliness_ = true;
    if (e.resumed) ev_resumed_ = true;
    if (e.fault) {
      ev_fault_drive_ = e.first_faulted_drive;
      ev_fault_ = true;
    }
    if (e.non_finite) {
      ev_bad_coil_ = e.first_bad_coil;
      ev_non_finite_ = true;
    }
    if (e.self_test_done) self_test_done_ = true;
    state_ = static_cast<int>(state);
    return news;
  }

  void log_state_change() {
    const int now = state_.load();
    if (now == logged_state_) return;
    spdlog::info("section {}: {} -> {}", setup_.section.section_id,
                 md::section_state_name(static_cast<md::SectionState>(logged_state_)),
                 md::section_state_name(static_cast<md::SectionState>(now)));
    logged_state_ = now;
  }

  void report_events() {
    const int id = setup_.section.section_id;
    auto post = [&](mf::dds::EventSeverity sev, mf::dds::EventKind kind, std::string text) {
      mf::dds::EventRecord e;
      e.severity = sev;
      e.kind = kind;
      e.section_id = id;
      e.topic = std::string(mf::dds::kCoilTargetsTopic.name);
      e.text = std::move(text);
      rt_.events().post(std::move(e));
    };
    if (ev_deadline_.exchange(false))
      post(mf::dds::EventSeverity::kShutoff, mf::dds::EventKind::kFailsafe,
           fmt::format("section {} fail-safe: no targets within {:.0f} ms, every coil ramped to 0 A", id,
                       setup_.section.target_deadline_s * 1e3));
    if (ev_liveliness_.exchange(false))
      post(mf::dds::EventSeverity::kShutoff, mf::dds::EventKind::kFailsafe,
           fmt::format("section {} fail-safe: the controller's liveliness was lost, every coil ramped to 0 A", id));
    if (ev_resumed_.exchange(false))
      post(mf::dds::EventSeverity::kInfo, mf::dds::EventKind::kModeChange, fmt::format("section {} resumed", id));
    if (ev_fault_.exchange(false))
      post(mf::dds::EventSeverity::kShutoff, mf::dds::EventKind::kFault,
           fmt::format("section {} fault: drive {} faulted (supply {}); 0 A until a fault reset", id, ev_fault_drive_.load(),
                       supply_.tripped() ? "cut out" : "on"));
    if (ev_non_finite_.exchange(false))
      post(mf::dds::EventSeverity::kError, mf::dds::EventKind::kFault,
           fmt::format("section {}: a non-finite target for coil {} was set to 0 A", id, ev_bad_coil_.load()));
  }

  mf::service::Runtime& rt_;
  SectionSetup setup_;
  md::SimSectionBackend backend_;
  md::SectionController section_;
  md::SupplyModel supply_;
  mf::dds::ContentFilter filter_;
  // Before the readers: their receive threads use these from the first sample on.
  mf::realtime::Wakeup wake_;
  md::CommandGuard guard_;
  std::atomic<bool> resting_{false}, inject_pending_{false}, report_pending_{false};
  mf::dds::LatestSample<mf::msg::CoilTargetsPubSubType> targets_;
  mf::dds::Reader<mf::msg::ControllerStatePubSubType> controller_;
  mf::dds::Writer<mf::msg::CoilFeedbackPubSubType> feedback_;
  std::optional<mf::dds::ContentFilter> partner_filter_;
  std::optional<mf::dds::LatestSample<mf::msg::CoilFeedbackPubSubType>> partner_;
  std::atomic<bool> drives_on_{false}, drives_off_{false}, fault_reset_{false}, self_test_{false}, self_test_done_{false};
  std::atomic<bool> ev_deadline_{false}, ev_liveliness_{false}, ev_resumed_{false}, ev_fault_{false}, ev_non_finite_{false};
  std::atomic<int> ev_fault_drive_{-1}, ev_bad_coil_{-1}, state_{0};
  int logged_state_ = 0;
  mf::realtime::TripleBuffer<mf::msg::CoilFeedback> outbox_;
  mf::realtime::Wakeup outbox_ready_;
  mf::realtime::Wakeup news_;
  double partner_current_ = 0;  // fieldbus thread only
  mf::realtime::LoopStats& loop_stats_;
  std::mutex inject_mutex_;
  int inject_drive_ = -1;
  md::InjectedFault inject_fault_ = md::InjectedFault::kNone;
};

}  // namespace

int main(int argc, char** argv) {
  int section = -1;
  return mf::service::Runtime::main(
      argc, argv, "amplifier",
      [&](CLI::App& app) { app.add_option("--section", section, "stator section id")->required(); },
      [&](mf::service::Runtime& rt) {
        SectionSetup setup;
        try {
          setup = md::section_setup(rt.installation(), section);
        } catch (const std::exception& e) {
          spdlog::error("{}", e.what());
          return 2;
        }
        AmplifierService service(rt, setup);
        return service.run();
      });
}
