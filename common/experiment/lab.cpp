#include "common/experiment/lab.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "common/config/parameters.hpp"
#include "common/control/safety.hpp"

namespace mf::experiment {

Lab::Lab(const ExperimentContext& c, ExperimentResult& r) : c_(c), r_(r), inst_(c.installation) {
  // The deployed configs allow for an operating system sharing the plant's host (20 frames, 25 ms); in lockstep
  // nothing waits, so the experiments keep the thesis's 5 frames (§3.4.2) and the schema's 5 ms deadline.
  set("controller.safety.stale_frames", 5);
  set("amplifier.target_deadline_s", 0.005);
}

Lab::~Lab() { finish_loop(); }

void Lab::set(const std::string& path, double value) {
  if (auto why = mf::config::set_parameter(inst_, path, value); !why.empty())
    throw std::invalid_argument(path + ": " + why);
}

void Lab::finish_loop() {
  if (loop_) r_.simulated_s += loop_->time_s();
  loop_.reset();
}

mf::harness::ClosedLoop& Lab::levitate(bool estimator, double settle_s) {
  finish_loop();
  mf::harness::ClosedLoopOptions o;
  o.seed = c_.seed;
  loop_ = std::make_unique<mf::harness::ClosedLoop>(inst_, c_.models, *c_.model, o);
  if (auto why = loop_->start_up(); !why.empty()) throw std::runtime_error(inst_.name() + " did not levitate: " + why);
  loop_->controller().set_estimator_enabled(estimator);
  loop_->run_for(settle_s);
  loop_->clear_samples();
  loop_->clear_contacts();
  return *loop_;
}

void Lab::goal(int axis, double value) {
  mf::planner::Vector6 g = loop_->planner().output().position;
  std::array<bool, 6> mask{};
  g[axis] = value;
  mask[axis] = true;
  if (auto v = loop_->planner().goal(g, mask); !v.accepted) throw std::runtime_error("goal refused: " + v.reason);
}

void Lab::goal_xy(double x_m, double y_m) {
  mf::planner::Vector6 g = loop_->planner().output().position;
  g[0] = x_m;
  g[1] = y_m;
  if (auto v = loop_->planner().goal(g, {true, true, false, false, false, false}); !v.accepted)
    throw std::runtime_error("goal refused: " + v.reason);
}

void Lab::shape(const mf::planner::ShapeRequest& request) {
  if (auto v = loop_->planner().shape(request, false); !v.accepted) throw std::runtime_error("shape refused: " + v.reason);
}

bool Lab::run_until_idle(double max_s, double settle_s) {
  const double until = loop_->time_s() + max_s;
  loop_->step();
  while (loop_->planner().mode() != mf::planner::Mode::kIdle && loop_->time_s() < until) {
    if (failed()) return false;
    loop_->step();
  }
  return run_for(settle_s);
}

bool Lab::run_for(double s) {
  const double until = loop_->time_s() + s;
  while (loop_->time_s() < until - 1e-9) {
    if (failed()) return false;
    loop_->step();
  }
  return !failed();
}

void Lab::hold(double s) {
  if (!run_for(s)) throw std::runtime_error(fmt::format("{} at {:.3f} s", failure(), loop_->time_s()));
}

bool Lab::failed() const {
  const auto& out = loop_->controller().output();
  return out.state == mf::control::ControllerState::kShutOff || loop_->supply_tripped() ||
         (out.state == mf::control::ControllerState::kActive && loop_->contacts().ongoing_s >= kLandedAfterS);
}

std::string Lab::failure() const {
  const auto& out = loop_->controller().output();
  if (out.state == mf::control::ControllerState::kShutOff)
    return std::string("shut off: ") + mf::control::shutoff_name(out.shutoff);
  if (loop_->supply_tripped()) return "a power supply tripped";
  if (loop_->contacts().ongoing_s >= kLandedAfterS)
    return fmt::format("the mover landed on the stator (in contact {:.0f} ms without a break)", kLandedAfterS * 1e3);
  return "";
}

void Lab::keep_run(const std::string& label) { r_.runs.push_back({label, loop_->samples()}); }

void Lab::keep_failed_run() {
  if (!loop_) return;
  keep_run("at-failure");
  plot("at_failure_axes", "axes", {"at-failure"}, "the run that failed: " + r_.failure);
}

void Lab::result_run(const std::string& label, Samples samples) { r_.runs.push_back({label, std::move(samples)}); }

void Lab::plot(const std::string& file_stem, const std::string& kind, std::vector<std::string> runs,
               const std::string& title) {
  r_.plots.push_back({file_stem + ".png", kind, std::move(runs), title});
}

void Lab::metric(const std::string& name, double ours, double thesis) {
  r_.metrics.emplace_back(name, ours);
  if (!std::isnan(thesis)) r_.thesis.emplace_back(name, thesis);
}

void Lab::note(const std::string& text) { r_.notes.push_back(text); }

void Lab::progress(const std::string& text) const {
  if (c_.progress) c_.progress(text);
}

}  // namespace mf::experiment
