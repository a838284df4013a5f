#include "common/planner/planner.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "common/planner/shape_path.hpp"

namespace mf::planner {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

Eigen::Matrix<double, 1, 1> scalar(double v) { return Eigen::Matrix<double, 1, 1>(v); }

}  // namespace

const char* mode_name(Mode mode) {
  switch (mode) {
    case Mode::kIdle: return "idle";
    case Mode::kMoving: return "moving";
    case Mode::kShape: return "shape";
    case Mode::kApproach: return "approaching";
    case Mode::kPlaying: return "playing";
    case Mode::kLearning: return "learning";
  }
  return "?";
}

void Planner::configure(const PlannerConfig& c) {
  config_ = c;
  xy_.set_limits(c.xy_speed_m_per_s, c.xy_acceleration_m_per_s2, c.step_s);
  single_[0].set_limits(c.z_speed_m_per_s, c.z_acceleration_m_per_s2, c.step_s);
  for (int i = 1; i < 4; ++i) single_[i].set_limits(c.rotation_speed_rad_per_s, c.rotation_acceleration_rad_per_s2, c.step_s);
}

void Planner::reset(const Vector6& pose) {
  out_.position = pose;
  out_.feedforward.setZero();
  out_.log_run = false;
  idle_here();
  ramping_ = false;
}

void Planner::idle_here() {
  xy_.reset(out_.position.head<2>());
  for (int i = 0; i < 4; ++i) single_[i].reset(scalar(out_.position[2 + i]));
  out_.velocity.setZero();
  out_.mode = Mode::kIdle;
}

Verdict Planner::check_pose(const Vector6& p) const {
  if (!p.allFinite()) return {false, "the goal is not a finite number"};
  if (std::abs(p[kX]) > config_.travel_x_m || std::abs(p[kY]) > config_.travel_y_m)
    return {false, fmt::format("x {:.1f} mm, y {:.1f} mm puts the mover's edge past the stator's edge (allowed |x| <= "
                               "{:.1f} mm, |y| <= {:.1f} mm)",
                               p[kX] * 1e3, p[kY] * 1e3, config_.travel_x_m * 1e3, config_.travel_y_m * 1e3)};
  if (p[kZ] < config_.z_min_m || p[kZ] > config_.z_max_m)
    return {false, fmt::format("z {:.2f} mm is outside the levitation range {:.1f} to {:.1f} mm", p[kZ] * 1e3,
                               config_.z_min_m * 1e3, config_.z_max_m * 1e3)};
  if (std::abs(p[kAlpha]) > config_.tilt_max_rad || std::abs(p[kBeta]) > config_.tilt_max_rad)
    return {false, fmt::format("roll {:.2f} deg / pitch {:.2f} deg exceeds +-{:.2f} deg", p[kAlpha] * kRadToDeg,
                               p[kBeta] * kRadToDeg, config_.tilt_max_rad * kRadToDeg)};
  return {true, ""};
}

Verdict Planner::check_box(double x0, double x1, double y0, double y1) const {
  const double xl = std::min(x0, x1), xh = std::max(x0, x1), yl = std::min(y0, y1), yh = std::max(y0, y1);
  const double tx = config_.travel_x_m, ty = config_.travel_y_m;
  if (xl < -tx || xh > tx || yl < -ty || yh > ty)
    return {false, fmt::format("the path spans x {:.1f} to {:.1f} mm, y {:.1f} to {:.1f} mm: past the stator's edge "
                               "(allowed |x| <= {:.1f} mm, |y| <= {:.1f} mm)",
                               xl * 1e3, xh * 1e3, yl * 1e3, yh * 1e3, tx * 1e3, ty * 1e3)};
  return {true, ""};
}

void Planner::begin_ramps_to(const Vector6& target, const std::array<bool, 6>& mask) {
  // The x-y pair moves together (Appendix A); each axis of the pair not named keeps its reference.
  if (mask[kX] || mask[kY]) {
    Eigen::Vector2d g = xy_.goal();
    if (mask[kX]) g.x() = target[kX];
    if (mask[kY]) g.y() = target[kY];
    if ((g - out_.position.head<2>()).norm() <= config_.max_step_m && xy_.velocity().isZero()) {
      out_.position.head<2>() = g;  // a step (§3.2)
      xy_.reset(g);
    } else {
      xy_.set_goal(g);
    }
  }
  for (int i = 0; i < 4; ++i) {
    const int a = 2 + i;
    if (!mask[a]) continue;
    const double limit = a == kZ ? config_.max_step_m : config_.max_step_rad;
    if (std::abs(target[a] - out_.position[a]) <= limit && single_[i].velocity().isZero()) {
      out_.position[a] = target[a];
      single_[i].reset(scalar(target[a]));
    } else {
      single_[i].set_goal(scalar(target[a]));
    }
  }
  ramping_ = true;
}

void Planner::step_ramps() {
  bool arrived = true;
  const auto s = xy_.step();
  out_.position.head<2>() = s.position;
  out_.velocity.head<2>() = s.velocity;
  arrived &= s.arrived;
  for (int i = 0; i < 4; ++i) {
    const auto r = single_[i].step();
    out_.position[2 + i] = r.position[0];
    out_.velocity[2 + i] = r.velocity[0];
    arrived &= r.arrived;
  }
  if (arrived) ramping_ = false;
}

Verdict Planner::goal(const Vector6& target, const std::array<bool, 6>& mask) {
  if (out_.mode == Mode::kShape || out_.mode == Mode::kPlaying || out_.mode == Mode::kApproach ||
      out_.mode == Mode::kLearning)
    return {false, fmt::format("busy ({}): stop it first", mode_name(out_.mode))};
  Vector6 full = out_.position;
  for (int a = 0; a < 6; ++a)
    if (mask[a]) full[a] = target[a];
  if (auto v = check_pose(full); !v.accepted) return v;
  begin_ramps_to(full, mask);
  out_.mode = Mode::kMoving;
  return {true, "moving"};
}

size_t Planner::record_steps(const ShapeRequest& r, double step_s) {
  double duration = 0;
  if (r.kind == ShapeRequest::kRectangle) {
    duration = 2 * (std::abs(r.width_m) + std::abs(r.height_m)) * r.loops / r.speed_m_per_s +
               4.0 * r.loops * r.speed_m_per_s / r.acceleration_m_per_s2;
  } else {
    ShapeSpec spec;
    spec.radius_x_m = r.radius_x_m;
    spec.radius_y_m = r.radius_y_m;
    spec.max_speed_m_per_s = r.speed_m_per_s;
    spec.acceleration_m_per_s2 = r.acceleration_m_per_s2;
    spec.loops = std::max(1, r.loops);
    if (!(r.radius_x_m > 0) || !(r.radius_y_m > 0) || !(r.speed_m_per_s > 0) || !(r.acceleration_m_per_s2 > 0)) return 0;
    duration = r.kind == ShapeRequest::kFigureEight ? FigureEight(spec).duration_s() : Ellipse(spec).duration_s();
  }
  return static_cast<size_t>(duration / step_s * 1.2) + 100;
}

Verdict Planner::shape(const ShapeRequest& r, bool record) {
  Trajectory buffer;
  if (record) {
    const size_t steps = record_steps(r, config_.step_s);
    buffer.position.reserve(steps);
    buffer.feedforward.reserve(steps);
  }
  return shape(r, record ? &buffer : nullptr);
}

Verdict Planner::shape(const ShapeRequest& r, Trajectory* record_buffer) {
  if (out_.mode != Mode::kIdle) return {false, fmt::format("busy ({}): stop it first", mode_name(out_.mode))};
  if (!(r.speed_m_per_s > 0) || !(r.acceleration_m_per_s2 > 0) || r.loops < 1)
    return {false, "a shape needs a positive speed and acceleration and at least one loop"};
  // Where it starts: here, or the left point (a rectangle's first corner) of the path around the given centre.
  const Eigen::Vector2d start = shape_start(r, out_.position.head<2>());
  const double x0 = start.x(), y0 = start.y();
  const bool approach = std::hypot(x0 - out_.position[kX], y0 - out_.position[kY]) > 1e-9;
  ellipse_.reset();
  eight_.reset();
  corners_.clear();
  ShapeSpec spec;
  spec.start_m = {x0, y0};
  spec.radius_x_m = r.radius_x_m;
  spec.radius_y_m = r.radius_y_m;
  spec.max_speed_m_per_s = r.speed_m_per_s;
  spec.acceleration_m_per_s2 = r.acceleration_m_per_s2;
  spec.loops = r.loops;
  double duration = 0;
  if (r.kind == ShapeRequest::kRectangle) {
    if (r.width_m == 0 || r.height_m == 0) return {false, "a rectangle needs a width and a height"};
    if (auto v = check_box(x0, x0 + r.width_m, y0, y0 + r.height_m); !v.accepted) return v;
    for (int l = 0; l < r.loops; ++l) {
      corners_.push_back({x0 + r.width_m, y0});
      corners_.push_back({x0 + r.width_m, y0 + r.height_m});
      corners_.push_back({x0, y0 + r.height_m});
      corners_.push_back({x0, y0});
    }
    corner_ = 0;
    const double perimeter = 2 * (std::abs(r.width_m) + std::abs(r.height_m)) * r.loops;
    duration = perimeter / r.speed_m_per_s + 4.0 * r.loops * r.speed_m_per_s / r.acceleration_m_per_s2;
  } else {
    if (!(r.radius_x_m > 0) || !(r.radius_y_m > 0)) return {false, "a shape needs positive radii"};
    if (auto v = check_box(x0, x0 + 2 * r.radius_x_m, y0 - r.radius_y_m, y0 + r.radius_y_m); !v.accepted) return v;
    if (r.kind == ShapeRequest::kFigureEight) {
      eight_.emplace(spec);
      duration = eight_->duration_s();
    } else {
      ellipse_.emplace(spec);
      duration = ellipse_->duration_s();
    }
  }
  shape_t_ = 0;
  shape_origin_ = out_.position;
  shape_origin_[kX] = x0;
  shape_origin_[kY] = y0;
  rectangle_speed_ = r.speed_m_per_s;
  rectangle_acceleration_ = r.acceleration_m_per_s2;
  recording_ = record_buffer != nullptr;
  if (recording_) {
    std::swap(record_, *record_buffer);
    record_.step_s = config_.step_s;
    record_.position.clear();  // keeps the caller's reserved capacity
    record_.feedforward.clear();
  }
  if (approach) {
    std::array<bool, 6> xy{};
    xy[kX] = xy[kY] = true;
    begin_ramps_to(shape_origin_, xy);
    out_.mode = Mode::kApproach;
    shape_after_approach_ = true;
    dwell_left_ = 0;
    return {true, fmt::format("ramping to its start (x {:.1f} mm, y {:.1f} mm), then running for about {:.1f} s",
                              x0 * 1e3, y0 * 1e3, duration)};
  }
  begin_shape();
  return {true, fmt::format("running for about {:.1f} s", duration)};
}

// The shape set up by shape() begins here, at its start (x0, y0), at rest.
void Planner::begin_shape() {
  if (!corners_.empty()) {
    xy_.set_limits(rectangle_speed_, rectangle_acceleration_, config_.step_s);
    xy_.reset(out_.position.head<2>());
    xy_.set_goal(corners_[0]);
  }
  shape_origin_ = out_.position;
  out_.mode = Mode::kShape;
  start_run();
}

Verdict Planner::check_play(const Trajectory& t) const {
  if (out_.mode != Mode::kIdle) return {false, fmt::format("busy ({}): stop it first", mode_name(out_.mode))};
  if (t.size() == 0) return {false, "the trajectory has no steps"};
  if (std::abs(t.step_s - config_.step_s) > 1e-12)
    return {false, fmt::format("the trajectory's step is {} s, the planner's {} s", t.step_s, config_.step_s)};
  if (t.feedforward.size() != t.size()) return {false, "the trajectory needs one feed-forward row per step"};
  for (size_t i = 0; i < t.size(); ++i)
    if (auto v = check_pose(t.position[i]); !v.accepted) return {false, fmt::format("step {}: {}", i + 1, v.reason)};
  return {true, ""};
}

Verdict Planner::play(Trajectory t, int learn_iterations) {
  if (t.feedforward.size() != t.size()) t.feedforward.assign(t.size(), Vector6::Zero());
  std::vector<Vector6> buffer(t.size());
  return play(t, buffer, learn_iterations);
}

Verdict Planner::play(Trajectory& t, std::vector<Vector6>& buffer, int learn_iterations) {
  if (auto v = check_play(t); !v.accepted) return v;
  if (learn_iterations > 0 && !pose_valid_) return {false, "learning needs the measured pose, and none is arriving"};
  if (buffer.size() != t.size()) return {false, "the measurement buffer must have one row per step"};
  std::swap(playing_, t);
  std::swap(measured_, buffer);
  iterations_total_ = std::max(0, learn_iterations);
  iteration_ = iterations_total_ > 0 ? 1 : 0;
  learned_.reset();
  summary_.reset();
  approach_run_start();
  return {true, iterations_total_ > 0 ? fmt::format("learning over {} runs of {} steps", iterations_total_, playing_.size())
                                      : fmt::format("playing {} steps", playing_.size())};
}

void Planner::start_run() {
  ++out_.run_id;
  out_.log_run = true;
}

void Planner::stop() {
  if (recording_ && out_.mode == Mode::kShape) recorded_ = std::move(record_);
  recording_ = false;
  shape_after_approach_ = false;
  iteration_ = iterations_total_ = 0;
  out_.log_run = false;
  out_.feedforward.setZero();
  // Decelerate from the current velocity to rest at the stopping point (eq. A.3), never a jump in velocity.
  xy_.set_limits(config_.xy_speed_m_per_s, config_.xy_acceleration_m_per_s2, config_.step_s);
  xy_.reset(out_.position.head<2>(), out_.velocity.head<2>());
  xy_.set_goal(xy_.stopping_point());
  for (int i = 0; i < 4; ++i) {
    single_[i].reset(scalar(out_.position[2 + i]), scalar(out_.velocity[2 + i]));
    single_[i].set_goal(single_[i].stopping_point());
  }
  ramping_ = true;
  out_.mode = Mode::kMoving;
}

void Planner::finish_playback() {
  out_.log_run = false;
  out_.feedforward.setZero();
  out_.velocity.setZero();
  if (iterations_total_ > 0) {
    if (!config_.inline_ilc) {
      out_.mode = Mode::kLearning;  // hold here until the caller has updated the efforts
      handed_out_ = false;
      return;
    }
    summary_ = ilc_update(playing_, measured_, config_.ilc);
    summary_->run = iteration_;
    after_learning_update();
    return;
  }
  idle_here();
}

void Planner::after_learning_update() {
  if (iteration_ < iterations_total_) {
    ++iteration_;
    approach_run_start();
    return;
  }
  learned_ = std::move(playing_);
  iteration_ = iterations_total_ = 0;
  idle_here();
}

void Planner::approach_run_start() {
  std::array<bool, 6> all;
  all.fill(true);
  begin_ramps_to(playing_.position[0], all);
  out_.mode = Mode::kApproach;
  // A learning run starts from rest there (planner.ilc.dwell_s); a plain playback at once.
  dwell_left_ = iterations_total_ > 0 ? static_cast<int>(std::lround(config_.ilc.dwell_s / config_.step_s)) : 0;
}

void Planner::take_learning_run(Trajectory& trajectory, std::vector<Vector6>& measured) {
  std::swap(trajectory, playing_);
  std::swap(measured, measured_);
  handed_out_ = true;
}

void Planner::resume_learning(Trajectory& trajectory, std::vector<Vector6>& measured, const IlcSummary& summary) {
  if (out_.mode != Mode::kLearning || !handed_out_) return;
  std::swap(trajectory, playing_);
  std::swap(measured, measured_);
  handed_out_ = false;
  summary_ = summary;
  summary_->run = iteration_;
  after_learning_update();
}

const PlannerOutput& Planner::update(const PlannerInputs& in) {
  ++out_.step;
  pose_valid_ = in.pose_valid;
  switch (out_.mode) {
    case Mode::kIdle:
      out_.velocity.setZero();
      if (in.follow_resting_mover && in.pose_valid) {
        out_.position[kX] = in.measured[kX];
        out_.position[kY] = in.measured[kY];
        out_.position[kGamma] = in.measured[kGamma];
        out_.position[kAlpha] = out_.position[kBeta] = 0;
        idle_here();  // the ramps start from here
      }
      break;
    case Mode::kLearning:
      out_.velocity.setZero();
      break;
    case Mode::kMoving:
      step_ramps();
      if (!ramping_) out_.mode = Mode::kIdle;
      break;
    case Mode::kApproach:
      step_ramps();
      if (!ramping_ && shape_after_approach_) {
        shape_after_approach_ = false;
        begin_shape();
      } else if (!ramping_ && dwell_left_ > 0) {
        --dwell_left_;
      } else if (!ramping_) {
        out_.mode = Mode::kPlaying;
        play_index_ = 0;
        start_run();
      }
      break;
    case Mode::kPlaying: {
      const size_t i = play_index_;
      const Vector6 prev = out_.position;
      out_.position = playing_.position[i];
      out_.velocity = (out_.position - prev) / config_.step_s;
      out_.feedforward = playing_.feedforward[i];
      if (in.pose_valid) {
        measured_[i] = in.measured;
        if (coil_heights_) measured_[i][kZ] -= coil_heights_->height_at(out_.position[kX], out_.position[kY]);  // §7.3
      } else {
        measured_[i] = i > 0 ? measured_[i - 1] : out_.position;
      }
      pose_missing_steps_ = in.pose_valid ? 0 : pose_missing_steps_ + 1;
      if (iterations_total_ > 0 && pose_missing_steps_ > 20) {  // learning from held values would learn nonsense
        aborted_ = Abort{iteration_, pose_missing_steps_};
        pose_missing_steps_ = 0;
        stop();
        break;
      }
      if (++play_index_ >= playing_.size()) finish_playback();
      break;
    }
    case Mode::kShape: {
      bool done = false;
      if (!corners_.empty()) {
        const auto s = xy_.step();
        out_.position.head<2>() = s.position;
        out_.velocity.head<2>() = s.velocity;
        if (s.arrived && ++corner_ < corners_.size()) xy_.set_goal(corners_[corner_]);
        done = s.arrived && corner_ >= corners_.size();
      } else {
        shape_t_ += config_.step_s;
        const double end = ellipse_ ? ellipse_->duration_s() : eight_->duration_s();
        const PathPoint p = ellipse_ ? ellipse_->at(std::min(shape_t_, end)) : eight_->at(std::min(shape_t_, end));
        out_.position.head<2>() = p.position_m;
        out_.velocity.head<2>() = p.velocity_m_per_s;
        done = shape_t_ >= end;
      }
      if (recording_) {
        record_.position.push_back(out_.position);
        record_.feedforward.push_back(Vector6::Zero());
      }
      if (done) {
        if (recording_) recorded_ = std::move(record_);
        recording_ = false;
        out_.log_run = false;
        xy_.set_limits(config_.xy_speed_m_per_s, config_.xy_acceleration_m_per_s2, config_.step_s);
        idle_here();
      }
      break;
    }
  }
  return out_;
}

std::optional<IlcSummary> Planner::take_iteration_summary() {
  auto s = summary_;
  summary_.reset();
  return s;
}

std::optional<Trajectory> Planner::take_recording() {
  auto r = std::move(recorded_);
  recorded_.reset();
  return r;
}

std::string Planner::Abort::reason() const {
  return fmt::format("learning run {} abandoned: no measured pose for {} steps", run, missing_steps);
}

std::optional<Planner::Abort> Planner::take_abort() {
  auto r = aborted_;
  aborted_.reset();
  return r;
}

std::optional<Trajectory> Planner::take_learned() {
  auto l = std::move(learned_);
  learned_.reset();
  return l;
}

}  // namespace mf::planner
