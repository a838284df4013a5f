// planner: one process per mover. Publishes mf/reference at the planner rate from the common/planner core,
// answers goal / shape / play / record / learn / stop commands, and publishes its state on mf/planner/state.
// Motion is refused while the mover does not levitate (mf/controller/state says why), and a run stops when the
// controller shuts off. The 1 kHz thread never blocks: commands reach it through a mailbox it polls without
// waiting (common/realtime/mailbox.hpp), file I/O and the ILC's FFT run on the command and I/O threads.
#include <pthread.h>
#include <time.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/dds/clock.hpp"
#include "common/dds/latest_sample.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/config/parameters.hpp"
#include "common/control/from_config.hpp"
#include "common/control/lift_check.hpp"
#include "common/planner/shape_path.hpp"
#include "common/magnetics/harmonic_model.hpp"
#include "common/planner/arguments.hpp"
#include "common/planner/from_config.hpp"
#include "common/planner/reference_schedule.hpp"
#include "common/realtime/mailbox.hpp"
#include "common/realtime/periodic_timer.hpp"
#include "common/realtime/thread_policy.hpp"
#include "common/realtime/triple_buffer.hpp"
#include "common/service/runtime.hpp"
#include "common/translate/controller.hpp"
#include "common/translate/planner.hpp"
#include "controllerPubSubTypes.h"
#include "posePubSubTypes.h"
#include "referencePubSubTypes.h"

namespace mp = mf::planner;

namespace {


// A request the 1 kHz thread carries out on the core; the command thread waits for its verdict.
// Its storage is made and freed by the command thread: the 1 kHz thread only swaps buffers with the core.
struct Request {
  enum Kind { kGoal, kShape, kPlay, kStop, kConfigure } kind = kStop;
  mp::PlannerConfig config;
  mp::GoalArgs goal;
  mp::ShapeRequest shape;
  bool record = false;
  mp::Trajectory buffer;                // the trajectory to play, or the reserved record buffer
  std::vector<mp::Vector6> measured;    // measurement storage for a played trajectory
  int iterations = 0;
};

// Between the 1 kHz thread and the I/O thread (guarded by io_mutex_, which the 1 kHz thread only try_locks).
struct Exchange {
  std::optional<mp::Trajectory> recording, learned;  // to be written to output_file
  std::optional<mp::IlcSummary> summary;
  bool learning_run_out = false;    // run + measured hold a finished learning run to update
  bool learning_run_back = false;   // ... updated, with its summary, ready to go back in
  mp::Trajectory run;
  std::vector<mp::Vector6> measured;
  mp::IlcSummary update_summary;
  std::optional<mp::Planner::Abort> abort;
  mp::PlannerOutput output;
  int iteration = 0, iterations_total = 0;
};

class PlannerService {
 public:
  PlannerService(mf::service::Runtime& rt, int mover_index)
      : rt_(rt),
        mover_id_(static_cast<uint16_t>(rt.installation().movers(mover_index).id())),
        installation_(rt.installation()),
        reference_(rt.participant(), mf::dds::kReferenceTopic, &rt.events()),
        state_(rt.participant(), mf::dds::kPlannerStateTopic, &rt.events()),
        pose_filter_(mf::dds::mover_filter(mf::dds::kPoseTopic, mover_id_)),
        poses_(rt.participant(), mf::dds::kPoseTopic, &rt.events(), &pose_filter_),
        controller_state_(rt.participant(), mf::dds::kControllerStateTopic, &rt.events()),
        loop_stats_(rt.loop_stats("reference", 1.0 / rt.installation().planner().rate_hz())) {
    // The controller's state, kept by the receive thread for the command and the 1 kHz threads.
    controller_state_.on_data([this] {
      mf::msg::ControllerState m;
      while (controller_state_.take(m))
        if (m.mover_id() == mover_id_) {
          controller_view_.store(mf::translate::pack(mf::translate::from_controller_state(m)));
          controller_seen_ = true;
        }
    });
    auto config = mp::planner_config(rt.installation());
    config.inline_ilc = false;  // the ILC update runs on the I/O thread, not the 1 kHz one
    ilc_ = config.ilc;
    step_s_ = config.step_s;
    core_.configure(config);
    coil_map_ = mf::stator::CoilMap::from_config(rt.installation().stator());
    core_.set_coil_heights(&coil_map_);
    core_.reset(mp::start_pose(rt.installation(), mover_index));
    last_position_ = core_.output().position;
    travel_x_m_ = config.travel_x_m;
    travel_y_m_ = config.travel_y_m;
    lift_.configure(mf::control::controller_settings(rt.installation(), mover_index),
                    mf::control::lift_check_settings(rt.installation(), mover_index), &model_, &coil_map_);
  }

  int run() {
    rt_.on_command([this](const mf::msg::Command& c) { return on_command(c); });
    std::thread io([this] { io_loop(); });
    std::thread rt_thread([this] { realtime_loop(); });
    rt_.set_state(mf::service::Lifecycle::kActive, fmt::format("mover {} at {:.0f} Hz", mover_id_, 1.0 / core_.config().step_s));
    while (!rt_.wait_for_stop(std::chrono::milliseconds(500))) {
    }
    rt_thread.join();
    io_cv_.notify_all();
    io.join();
    return 0;
  }

 private:
  mf::service::CommandResult on_command(const mf::msg::Command& c) {
    if (c.mover_id() >= 0 && c.mover_id() != mover_id_) return {false, "not this mover"};
    auto req = std::make_unique<Request>();
    const auto words = mp::split_words(c.text().to_string());
    std::string out_file;
    switch (c.kind()) {
      case mf::msg::CMD_GOAL:
        req->kind = Request::kGoal;
        for (int a = 0; a < 6; ++a) {
          req->goal.mask[a] = c.axis_mask()[a];
          req->goal.target[a] = c.values()[a];
        }
        if (const auto why = unliftable(req->goal); !why.empty()) return refuse(why);
        break;
      case mf::msg::CMD_SHAPE:
      case mf::msg::CMD_RECORD: {
        req->kind = Request::kShape;
        std::vector<std::string> shape_words = words;
        if (c.kind() == mf::msg::CMD_RECORD) {  // "FILE shape ..."
          if (words.size() < 2) return {false, "record needs a file and a shape"};
          out_file = words[0];
          shape_words.erase(shape_words.begin());
          req->record = true;
        }
        if (auto r = mp::parse_shape(shape_words, req->shape); !r.ok) return {false, r.error};
        if (const auto why = unliftable(req->shape); !why.empty()) return refuse(why);
        if (req->record) {
          const size_t steps = mp::Planner::record_steps(req->shape, core_config_step());
          req->buffer.position.reserve(steps);
          req->buffer.feedforward.reserve(steps);
        }
        break;
      }
      case mf::msg::CMD_PLAY:
      case mf::msg::CMD_LEARN:
        req->kind = Request::kPlay;
        if (words.empty()) return {false, "name a trajectory file"};
        try {
          req->buffer = mp::read_trajectory(words[0]);
        } catch (const std::exception& e) {
          return {false, e.what()};
        }
        if (const auto why = unliftable(req->buffer, words[0]); !why.empty()) return refuse(why);
        req->measured.resize(req->buffer.size());
        if (c.kind() == mf::msg::CMD_LEARN) {
          req->iterations = static_cast<int>(c.values()[0]);
          if (req->iterations < 1) return {false, "learn needs at least one iteration"};
          out_file = words.size() > 1 ? words[1] : words[0];  // learned efforts saved back
        }
        break;
      case mf::msg::CMD_STOP:
        req->kind = Request::kStop;
        break;
      case mf::msg::CMD_SET_PARAMETER: {
        const std::string path = c.text().to_string();
        if (path.rfind("planner.", 0) != 0) return {false, "the planner sets planner.* parameters only"};
        if (auto why = mf::config::set_parameter(installation_, path, c.values()[0]); !why.empty()) return {false, why};
        req->kind = Request::kConfigure;
        req->config = mp::planner_config(installation_);
        req->config.inline_ilc = false;
        std::lock_guard lock(io_mutex_);
        ilc_ = req->config.ilc;
        break;
      }
      case mf::msg::CMD_GET_PARAMETER: {
        const std::string path = c.text().to_string();
        if (path.rfind("planner.", 0) != 0) return {false, "the planner answers planner.* parameters"};
        std::string value;
        if (auto why = mf::config::get_parameter(installation_, path, value); !why.empty()) return {false, why};
        return {true, value + " (running)"};
      }
      default:
        return {false, "the planner does not handle this command"};
    }
    const bool motion = req->kind == Request::kGoal || req->kind == Request::kShape || req->kind == Request::kPlay;
    mp::Verdict v;
    if (const std::string why = motion ? not_levitating() : ""; !why.empty()) {
      v = {false, why};
    } else if (const auto answer = mailbox_.ask(*req, std::chrono::seconds(1))) {
      v = *answer;
    } else {
      return {false, "the planner's 1 kHz loop did not take the command within 1 s"};
    }
    if (v.accepted && !out_file.empty()) {
      std::lock_guard lock(io_mutex_);
      output_file_ = out_file;
    }
    if (!v.accepted) return refuse(v.reason);
    return {v.accepted, v.reason};
  }

  mf::service::CommandResult refuse(const std::string& why) {
    mf::dds::EventRecord e;
    e.severity = mf::dds::EventSeverity::kWarning;
    e.kind = mf::dds::EventKind::kCommandRefused;
    e.mover_id = mover_id_;
    e.text = "planner refused: " + why;
    rt_.events().post(e);
    return {false, why};
  }

  // Why the coils could not hold the mover on its way to `goal` from where the reference is now ("" when they
  // can): common/control/lift_check.hpp, before the goal reaches the 1 kHz thread.
  std::string unliftable(const mp::GoalArgs& goal) {
    position_.take(last_position_);
    mp::Vector6 to = last_position_;
    for (int a = 0; a < 6; ++a)
      if (goal.mask[a]) to[a] = goal.target[a];
    if (!on_stator(to)) return "";  // the core refuses it, saying why
    return lift_.refusal(last_position_, to);
  }

  // The same for a shape, all around it from the reference now, and for a trajectory file, from the reference
  // now to its first step and on through every step.
  // A shape that cannot be held is refused with the nearest place within 40 mm where the same shape holds, as a
  // goal's turn is.
  std::string unliftable(const mp::ShapeRequest& shape) {
    position_.take(last_position_);
    static const char* kNames[] = {"circle", "ellipse", "figure eight", "rectangle"};
    const auto poses = mp::shape_waypoints(shape, last_position_, lift_.step_m());
    std::string why = unliftable_path(poses, std::string("this ") + kNames[shape.kind]);
    if (why.empty()) return why;
    const auto path_for = [&](const Eigen::Vector2d& d) {
      auto path = mp::shifted_shape_waypoints(shape, last_position_, d, lift_.step_m());
      for (const auto& p : path)
        if (!on_stator(p)) return std::vector<mp::Vector6>{};
      return path;
    };
    const auto d = lift_.nearest_shift(0.04, path_for);
    if (!d) return why;
    if (shape.centred)
      return why + fmt::format("; the same {} holds centred at x {:.1f} mm, y {:.1f} mm", kNames[shape.kind],
                               (shape.centre_m[0] + (*d)[0]) * 1e3, (shape.centre_m[1] + (*d)[1]) * 1e3);
    return why + fmt::format("; the same {} holds started from x {:.1f} mm, y {:.1f} mm (a goal there first)",
                             kNames[shape.kind], (last_position_[0] + (*d)[0]) * 1e3, (last_position_[1] + (*d)[1]) * 1e3);
  }
  std::string unliftable(const mp::Trajectory& trajectory, const std::string& file) {
    position_.take(last_position_);
    return unliftable_path(trajectory.position, "the way of " + file);
  }
  // From the reference now (last_position_) on through `poses`.
  std::string unliftable_path(const std::vector<mp::Vector6>& poses, const std::string& what) const {
    for (const auto& p : poses)
      if (!on_stator(p)) return "";  // the core refuses it, saying where
    return lift_.path_refusal(last_position_, poses, what);
  }
  bool on_stator(const mp::Vector6& p) const {
    return p.allFinite() && std::abs(p[0]) <= travel_x_m_ && std::abs(p[1]) <= travel_y_m_;
  }

  // Why motion cannot start now ("" when it can): the mover must levitate (mf/controller/state).
  std::string not_levitating() const {
    if (!controller_seen_.load()) return "no controller state on DDS: is this mover's controller running?";
    return mf::translate::not_levitating_reason(mf::translate::unpack(controller_view_.load()));
  }

  // On the 1 kHz thread, between two steps.
  mp::Verdict apply(Request& r) {
    mp::Verdict v{true, "stopping"};
    switch (r.kind) {
      case Request::kGoal: v = core_.goal(r.goal.target, r.goal.mask); break;
      case Request::kShape: v = core_.shape(r.shape, r.record ? &r.buffer : nullptr); break;
      case Request::kPlay: v = core_.play(r.buffer, r.measured, r.iterations); break;
      case Request::kStop: core_.stop(); break;
      case Request::kConfigure:
        core_.configure(r.config);
        v = {true, "applied"};
        break;
    }
    return v;
  }

  void realtime_loop() {
    spdlog::info("1 kHz thread: {}",
                 mf::realtime::ThreadPolicy::instance().enter("mf-planner", mf::realtime::ThreadClass::kLoop).text());
    mf::realtime::ThreadPolicy::prefault_stack();
    const int64_t period_ns = static_cast<int64_t>(core_.config().step_s * 1e9);
    mf::realtime::PeriodicTimer timer(period_ns);
    mf::msg::Reference msg;
    msg.mover_id(mover_id_);
    mf::msg::MoverPose pose;
    mp::PlannerInputs in;
    int64_t last_pose_ns = 0;
    mp::Mode last_mode = core_.mode();
    uint32_t last_run = 0;
    int last_iteration = 0;
    bool was_levitating = false;
    while (!rt_.stop_requested()) {
      mailbox_.poll([this](Request& r) { return apply(r); });
      // A run ends when the controller shuts off under it: the reference comes to rest where it is.
      const auto controller = mf::translate::unpack(controller_view_.load());
      const bool levitating = controller.levitating;
      if (was_levitating && !levitating && core_.mode() != mp::Mode::kIdle) {
        core_.stop();
        stopped_by_controller_ = true;
        io_cv_.notify_one();
      }
      was_levitating = levitating;
      const int64_t now = mf::dds::wall_ns();
      if (poses_.take(pose)) {  // the newest, handed over by the receive thread
        in.pose_valid = false;
        mf::translate::pose_input(pose, in);
        if (in.pose_valid) last_pose_ns = now;
      }
      in.pose_valid = now - last_pose_ns < mp::kPoseFreshNs;
      // Not under control (idle, drives only, shut off): the reference waits where the mover rests. Lifting off, it
      // holds still, so that the controller has a place to lift to.
      in.follow_resting_mover = controller_seen_ && controller.state != mf::control::ControllerState::kActive;
      const auto& out = core_.update(in);
      position_.write_slot() = out.position;  // for the lift check of the next goal (command thread)
      position_.publish();
      if (reference_schedule_.due(out, mf::dds::monotonic_ns())) {  // 1 kHz while it changes (reference_schedule.hpp)
        mf::translate::to_reference(out, now, msg);
        reference_.write(msg);
      }
      hand_over_results();
      if (out.mode != last_mode || out.run_id != last_run || core_.iteration() != last_iteration) {
        last_mode = out.mode;
        last_run = out.run_id;
        last_iteration = core_.iteration();
        publish_state_ = true;
        io_cv_.notify_one();
      }
      timer.wait_next();
      loop_stats_.record(timer.lateness_ns(), timer.lateness_ns() >= period_ns);
    }
  }

  // Results the core made this step go to the I/O thread; if it is busy, they wait for the next step.
  void hand_over_results() {
    if (!io_mutex_.try_lock()) return;
    auto& x = exchange_;
    if (!x.recording)
      if (auto rec = core_.take_recording()) x.recording = std::move(rec);
    if (!x.learned)
      if (auto learned = core_.take_learned()) x.learned = std::move(learned);
    if (auto s = core_.take_iteration_summary()) x.summary = s;
    if (auto why = core_.take_abort()) x.abort = why;
    if (core_.learning_update_pending() && !x.learning_run_out && !x.learning_run_back) {
      core_.take_learning_run(x.run, x.measured);
      x.learning_run_out = true;
    }
    if (x.learning_run_back) {
      core_.resume_learning(x.run, x.measured, x.update_summary);
      x.learning_run_back = false;
    }
    x.output = core_.output();
    x.iteration = core_.iteration();
    x.iterations_total = core_.iterations_total();
    io_mutex_.unlock();
  }

  void io_loop() {
    std::unique_lock lock(io_mutex_);
    std::optional<mp::IlcSummary> last_summary;
    auto& x = exchange_;
    while (!rt_.stop_requested()) {
      io_cv_.wait_for(lock, std::chrono::milliseconds(20));
      if (x.learning_run_out) {  // eq. 7.3 and the FFT filter, off the 1 kHz thread
        x.update_summary = mp::ilc_update(x.run, x.measured, ilc_);
        x.learning_run_out = false;
        x.learning_run_back = true;
      }
      if (stopped_by_controller_.exchange(false)) {
        mf::dds::EventRecord ev;
        ev.severity = mf::dds::EventSeverity::kWarning;
        ev.kind = mf::dds::EventKind::kModeChange;
        ev.mover_id = mover_id_;
        ev.text = "planner stopped its run: " + not_levitating();
        rt_.events().post(ev);
      }
      if (x.abort) {
        mf::dds::EventRecord ev;
        ev.severity = mf::dds::EventSeverity::kWarning;
        ev.kind = mf::dds::EventKind::kModeChange;
        ev.mover_id = mover_id_;
        ev.text = x.abort->reason();
        rt_.events().post(ev);
        x.abort.reset();
      }
      if (x.summary) {
        last_summary = x.summary;
        const auto& e = x.summary->mean_abs_error;
        spdlog::info("learning run {} done: mean |error| x {:.3f} y {:.3f} z {:.3f} mm, yaw {:.4f} deg", x.summary->run,
                     e[0] * 1e3, e[1] * 1e3, e[2] * 1e3, e[5] * 180 / M_PI);
        x.summary.reset();
        publish_state_ = true;
      }
      for (auto* t : {&x.recording, &x.learned}) {
        if (!*t) continue;
        try {
          mp::write_trajectory(output_file_, **t);
          spdlog::info("trajectory of {} steps written to {}", (*t)->size(), output_file_);
        } catch (const std::exception& ex) {
          mf::dds::EventRecord ev;
          ev.severity = mf::dds::EventSeverity::kError;
          ev.text = ex.what();
          rt_.events().post(ev);
        }
        t->reset();
      }
      if (publish_state_.exchange(false)) {
        mf::msg::PlannerState s;
        mf::translate::to_planner_state(mover_id_, x.output, x.iteration, x.iterations_total, last_summary,
                                        mf::dds::wall_ns(), s);
        state_.write(s);
      }
    }
  }

  double core_config_step() const { return step_s_; }

  mf::service::Runtime& rt_;
  uint16_t mover_id_;
  mf::config::Installation installation_;  // with the parameters changed since start (command thread only)
  mf::stator::CoilMap coil_map_;
  const mf::magnetics::HarmonicModel model_ = mf::magnetics::HarmonicModel::load(mf::magnetics::default_harmonic_model_path());
  mf::control::LiftCheck lift_;
  mf::realtime::TripleBuffer<mp::Vector6> position_;
  mp::Vector6 last_position_ = mp::Vector6::Zero();  // command thread
  double travel_x_m_ = 0, travel_y_m_ = 0;
  mp::Planner core_;
  mp::ReferenceSchedule reference_schedule_;  // 1 kHz thread
  mf::dds::Writer<mf::msg::ReferencePubSubType> reference_;
  mf::dds::Writer<mf::msg::PlannerStatePubSubType> state_;
  mf::dds::ContentFilter pose_filter_;
  mf::dds::LatestSample<mf::msg::MoverPosePubSubType> poses_;
  mp::IlcSettings ilc_;
  double step_s_ = 0.001;
  std::atomic<uint64_t> controller_view_{mf::translate::pack({})};  // before its reader, which fills it
  std::atomic<bool> controller_seen_{false}, stopped_by_controller_{false};
  mf::dds::Reader<mf::msg::ControllerStatePubSubType> controller_state_;
  mf::realtime::LoopStats& loop_stats_;
  mf::realtime::Mailbox<Request, mp::Verdict> mailbox_;
  std::mutex io_mutex_;
  std::condition_variable io_cv_;
  Exchange exchange_;
  std::string output_file_;
  std::atomic<bool> publish_state_{true};
};

}  // namespace

int main(int argc, char** argv) { return mf::service::main_per_mover<PlannerService>(argc, argv, "planner"); }
