// amplifier: one process per stator section, meant for the rack PC beside it (thesis §3.2-3.4). Takes the
// section's coil targets from DDS (a ContentFilteredTopic on section_id), drives them through the section backend
// at the fieldbus rate (2 kHz), publishes mf/coil_feedback, and keeps the section safe: the fail-safe of
// common/drive/section_controller when targets or the controller go away, clamps, faults, the self-test.
// Backend here: the simulation (common/drive/sim_backend); an EtherCAT master implements the same seam.
#include <time.h>

#include <atomic>
#include <mutex>
#include <semaphore>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "coilsPubSubTypes.h"
#include "common/dds/clock.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/drive/from_config.hpp"
#include "common/realtime/periodic_timer.hpp"
#include "common/realtime/scheduling.hpp"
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
        targets_(rt.participant(), mf::dds::kCoilTargetsTopic, &rt.events(), &filter_,
                 [&](auto& q) {  // the deadline is the installation's (fetched profile, then overridden)
                   const auto ns = static_cast<int64_t>(s.section.target_deadline_s * 1e9);
                   q.deadline().period = eprosima::fastrtps::Duration_t(static_cast<int32_t>(ns / 1'000'000'000),
                                                                       static_cast<uint32_t>(ns % 1'000'000'000));
                 }),
        controller_(rt.participant(), mf::dds::kControllerStatusTopic, nullptr),
        feedback_(rt.participant(), mf::dds::kCoilFeedbackTopic, &rt.events()) {
    section_.configure(s.section);
    supply_.configure(s.supply);
    if (s.partner >= 0) {
      partner_filter_ = mf::dds::section_filter(mf::dds::kCoilFeedbackTopic, static_cast<unsigned>(s.partner));
      partner_.emplace(rt.participant(), mf::dds::kCoilFeedbackTopic, nullptr, &*partner_filter_);
    }
  }

  int run() {
    rt_.on_command([this](const mf::msg::Command& c) { return on_command(c); });
    std::thread receive([this] { receive_loop(); });
    std::thread publish([this] { publish_loop(); });
    std::thread loop([this] { realtime_loop(); });
    rt_.set_state(mf::service::Lifecycle::kActive,
                  fmt::format("section {}: {} coils, {} drives", setup_.section.section_id, setup_.section.coil_count,
                              setup_.section.drive_count()));
    while (!rt_.wait_for_stop(std::chrono::milliseconds(2))) {
      report_events();
      log_state_change();
    }
    loop.join();
    receive.join();
    publish.join();
    report_events();
    return 0;
  }

  // DDS in, on its own thread: the newest own-section targets, the controller's liveliness, the partner's draw.
  void receive_loop() {
    mf::realtime::use_realtime_scheduling(79);  // the targets' way in: as urgent as the fieldbus
    mf::msg::CoilTargets t;
    mf::msg::CoilFeedback partner_msg;
    mf::msg::ControllerStatus status;
    while (!rt_.stop_requested()) {
      if (targets_.wait_for_data(std::chrono::milliseconds(5)) && targets_.take_latest(t)) {
        inbox_.write_slot() = t;
        inbox_.publish();
      }
      while (controller_.take(status)) {
      }
      const auto live = controller_.health();
      controller_alive_ = (live.liveliness_lost == 0 && live.liveliness_regained == 0) ||
                          live.liveliness_regained > live.liveliness_lost;
      deadline_missed_total_ = targets_.health().deadline_missed;
      if (partner_)
        while (partner_->take(partner_msg)) partner_current_ = partner_msg.supply_current_a();
    }
  }

  // DDS out, on its own thread: whatever feedback the fieldbus thread last handed over.
  void publish_loop() {
    mf::msg::CoilFeedback msg;
    while (!rt_.stop_requested()) {
      // Woken by the fieldbus thread (a semaphore post never blocks it), or every 10 ms to notice a stop.
      outbox_ready_.try_acquire_for(std::chrono::milliseconds(10));
      if (outbox_.take(msg)) feedback_.write(msg);
    }
  }

 private:
  mf::service::CommandResult on_command(const mf::msg::Command& c) {
    if (c.section_id() >= 0 && c.section_id() != setup_.section.section_id) return {false, "not this section"};
    switch (c.kind()) {
      case mf::msg::CMD_DRIVER_ENABLE: drives_on_ = true; return {true, "drives enabling"};
      case mf::msg::CMD_DRIVER_DISABLE: drives_off_ = true; return {true, "drives disabled"};
      case mf::msg::CMD_RESET:
        fault_reset_ = true;
        return {true, "fault reset"};
      case mf::msg::CMD_SELF_TEST: {
        self_test_done_ = false;
        self_test_ = true;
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
        std::lock_guard lock(inject_mutex_);
        inject_drive_ = drive;
        inject_fault_ = fault;
        return {true, "injected"};
      }
      default: return {false, "the amplifier does not handle this command"};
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
    spdlog::info("fieldbus thread: {}", mf::realtime::use_realtime_scheduling(80));
    const auto period_ns = static_cast<int64_t>(setup_.section.cycle_s * 1e9);
    const int drives = setup_.section.drive_count();
    std::array<md::DriveFeedback, md::kMaxDrives> fb{};
    mf::msg::CoilTargets targets;
    double own_current = 0, bus = setup_.supply.voltage_v;
    uint64_t cycle = 0, deadline_seen = 0;
    int published_state = -1;
    mf::realtime::PeriodicTimer timer(period_ns);
    while (!rt_.stop_requested()) {
      md::SectionInputs in;
      in.now_ns = mf::dds::monotonic_ns();
      in.new_targets = inbox_.take(targets);  // never waits: DDS runs on receive_loop()
      in.target_a = targets.current_a().data();
      in.target_enable = targets.enable();
      in.target_cycle = targets.cycle();
      const uint64_t missed = deadline_missed_total_.load();
      in.deadline_missed = missed != deadline_seen && !in.new_targets;
      deadline_seen = missed;
      in.controller_alive = controller_alive_.load();
      in.request_drives_on = drives_on_.exchange(false);
      in.request_drives_off = drives_off_.exchange(false);
      in.request_fault_reset = fault_reset_.exchange(false);
      in.request_self_test = self_test_.exchange(false);
      if (in.request_fault_reset) supply_.reset();  // the operator resets the supply with the drives
      if (inject_mutex_.try_lock()) {
        if (inject_drive_ >= 0) backend_.inject(inject_drive_, inject_fault_);
        inject_drive_ = -1;
        inject_mutex_.unlock();
      }
      const auto& out = section_.update(in, fb.data());
      // Targets are expected only while the section follows them: an idle or released section misses no deadline.
      targets_.set_deadline_events(out.state == md::SectionState::kActive);
      const int64_t sent_ns = mf::dds::wall_ns();
      backend_.cycle(out.commands.data(), fb.data());
      // The supply (simulated with the drives): this section's draw plus its partner's.
      own_current = md::section_supply_current_a(fb.data(), drives, bus, setup_.section.ticks_per_a);
      bus = supply_.update(own_current + partner_current_.load(), setup_.section.cycle_s);
      backend_.set_bus_voltage(bus);
      // Feedback at 1 kHz, every other fieldbus cycle (the topic's rate is 1-2 kHz): the controller runs at 1 kHz,
      // and on one machine eight sections at 2 kHz would cost more than they tell. A state change goes out at once.
      const bool changed = static_cast<int>(out.state) != published_state;
      if (++cycle % 2 == 0 || changed) {
        mf::translate::to_coil_feedback(setup_.section, out, fb.data(), cycle, sent_ns, mf::dds::wall_ns(), own_current,
                                        outbox_.write_slot());
        outbox_.publish();
        outbox_ready_.release();
        published_state = static_cast<int>(out.state);
      }
      collect_events(out.events, out.state);
      timer.wait_next();
    }
  }

  // The fieldbus thread only raises flags; report_events() (the main thread) turns them into mf/events.
  void collect_events(const md::SectionEvents& e, md::SectionState state) {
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
  mf::dds::Reader<mf::msg::CoilTargetsPubSubType> targets_;
  mf::dds::Reader<mf::msg::ControllerStatusPubSubType> controller_;
  mf::dds::Writer<mf::msg::CoilFeedbackPubSubType> feedback_;
  std::optional<mf::dds::ContentFilter> partner_filter_;
  std::optional<mf::dds::Reader<mf::msg::CoilFeedbackPubSubType>> partner_;
  std::atomic<bool> drives_on_{false}, drives_off_{false}, fault_reset_{false}, self_test_{false}, self_test_done_{false};
  std::atomic<bool> ev_deadline_{false}, ev_liveliness_{false}, ev_resumed_{false}, ev_fault_{false}, ev_non_finite_{false};
  std::atomic<int> ev_fault_drive_{-1}, ev_bad_coil_{-1}, state_{0};
  int logged_state_ = 0;
  mf::realtime::TripleBuffer<mf::msg::CoilTargets> inbox_;
  mf::realtime::TripleBuffer<mf::msg::CoilFeedback> outbox_;
  std::counting_semaphore<1 << 20> outbox_ready_{0};
  std::atomic<bool> controller_alive_{true};
  std::atomic<uint64_t> deadline_missed_total_{0};
  std::atomic<double> partner_current_{0};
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
