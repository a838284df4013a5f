#include "common/control/controller.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "common/geometry/euler.hpp"

namespace mf::control {
namespace {

constexpr int kReleaseCycles = 3;  // a section left behind gets 0 A with enable low this many times
constexpr int kMaxSectionId = 1024;

}  // namespace

const char* controller_state_name(ControllerState s) {
  switch (s) {
    case ControllerState::kIdle: return "idle";
    case ControllerState::kDrivesEnabled: return "drives enabled";
    case ControllerState::kActive: return "active";
    case ControllerState::kShutOff: return "shut off";
  }
  return "?";
}

void Controller::configure(const ControllerSettings& s, const mf::magnetics::HarmonicModel* model,
                           const mf::stator::CoilMap* map) {
  if (!model || !map || map->coils().empty()) throw std::invalid_argument("the controller needs a model and a coil map");
  if (!(s.period_s > 0)) throw std::invalid_argument("controller period must be positive");
  s_ = s;
  height_known_ = false;
  configured_gains_ = s.gains;
  model_ = model;
  map_ = map;
  derivative_.configure(s.derivative);
  estimator_.configure(s.estimator);
  selector_.configure(map, s.activation_square_m, s.max_active_coils);
  allocator_.configure(s.allocation);
  safety_.configure(s.safety);
  section_ids_.clear();
  std::vector<int> seen(kMaxSectionId, 0);
  for (const auto& c : map->coils()) {
    if (c.section_id < 0 || c.section_id >= kMaxSectionId) throw std::invalid_argument("section id out of range");
    if (!seen[c.section_id]++) section_ids_.push_back(c.section_id);
  }
  reports_.assign(section_ids_.size(), SectionReport::kUnknown);
  drives_enabled_.assign(section_ids_.size(), false);
  cycles_since_report_.assign(section_ids_.size(), 0);
  engaged_.assign(section_ids_.size(), false);
  engaged_cycles_.assign(section_ids_.size(), 0);
  followed_.assign(section_ids_.size(), false);
  commands_.assign(section_ids_.size(), SectionCommand{});
  release_left_.assign(section_ids_.size(), 0);
  slot_of_id_.assign(kMaxSectionId, -1);
  for (size_t i = 0; i < section_ids_.size(); ++i) {
    commands_[i].section_id = section_ids_[i];
    slot_of_id_[section_ids_[i]] = static_cast<int>(i);
  }
  out_ = ControllerOutputs{};
  out_.section_count = static_cast<int>(commands_.size());
  out_.sections = commands_.data();
  zero_outputs();
}

int Controller::section_slot(int id) const { return id >= 0 && id < kMaxSectionId ? slot_of_id_[id] : -1; }

void Controller::set_section_report(int section_id, SectionReport report, bool drives_enabled) {
  const int slot = section_slot(section_id);
  if (slot < 0) return;
  reports_[slot] = report;
  drives_enabled_[slot] = drives_enabled;
  cycles_since_report_[slot] = 0;
  if (report == SectionReport::kActive && engaged_[slot]) followed_[slot] = true;
}

std::string Controller::enable_drives() {
  if (out_.state == ControllerState::kShutOff) return "shut off: reset first";
  if (out_.state == ControllerState::kIdle) out_.state = ControllerState::kDrivesEnabled;
  return "";
}

std::string Controller::disable_drives() {
  out_.state = out_.state == ControllerState::kShutOff ? ControllerState::kShutOff : ControllerState::kIdle;
  return "";
}

std::string Controller::enable_control() {
  switch (out_.state) {
    case ControllerState::kIdle: return "drives are not enabled";
    case ControllerState::kShutOff: return std::string("shut off (") + shutoff_name(out_.shutoff) + "): reset first";
    case ControllerState::kActive: return "";
    case ControllerState::kDrivesEnabled: break;
  }
  for (size_t k = 0; k < reports_.size(); ++k)
    if (reports_[k] == SectionReport::kFault)
      return fmt::format("section {} still faulted: ctl drives reset first", section_ids_[k]);
  if (!have_reference_) return "no reference from the planner yet";
  if (!have_frame_) return "no pose of the mover yet";
  start_levitation();
  return "";
}

void Controller::start_levitation() {
  integral_.setZero();
  derivative_.reset();
  estimator_.reset();
  ki_enabled_ = false;  // resting on the stator with friction (§3.2): integrators of all axes but z off
  landing_ = false;
  out_.state = ControllerState::kActive;
  out_.shutoff = Shutoff::kNone;
  out_.shutoff_section = -1;
}

std::string Controller::disable_control() {
  if (out_.state == ControllerState::kActive) out_.state = ControllerState::kDrivesEnabled;
  landing_ = false;
  return "";
}

std::string Controller::land() {
  if (out_.state != ControllerState::kActive) return "";
  if (!landing_) landing_offset_m_ = 0;
  landing_ = true;
  return "";
}

// One cycle of a landing: the z reference sinks by landing_speed; once the mover no longer follows it (it rests on
// the cover sheet, the reference kLandedGapM below it) or it sank further than any gap, control ends at 0 A from
// there, which drops the mover by no more than that gap's part it had not yet sunk.
void Controller::land_step() {
  constexpr double kLandedGapM = 0.001, kDeepestM = 0.012;
  landing_offset_m_ = std::max(landing_offset_m_ - s_.landing_speed_m_per_s * s_.period_s, -kDeepestM);
  out_.reference_used[kZ] += landing_offset_m_;
  if (out_.measured[kZ] - out_.reference_used[kZ] > kLandedGapM || landing_offset_m_ <= -kDeepestM) {
    disable_control();
    out_.landed_now = true;
  }
}

std::string Controller::set_ki_enabled(bool on) {
  ki_enabled_ = on;
  return "";
}

std::string Controller::reset() {
  if (out_.state != ControllerState::kShutOff) return "";
  out_.state = ControllerState::kDrivesEnabled;
  out_.shutoff = Shutoff::kNone;
  out_.shutoff_section = -1;
  out_.shutoff_value = 0;
  // Every section hears enable low again: one that went fail-safe while cut off from this controller resumes only
  // after a disable (drive/section_controller), and it heard none while the shut-off's release went unheard.
  std::fill(release_left_.begin(), release_left_.end(), kReleaseCycles);
  return "";
}

namespace {

// Table 4.1's units: the linear axes' gains act on m and give N, the angular axes' on rad and give N m.
const char* gain_unit(const std::string& kind, int axis) {
  const bool linear = axis < 3;
  if (kind == "kp") return linear ? "N/m" : "N m/rad";
  if (kind == "ki") return linear ? "N/(m s)" : "N m/(rad s)";
  return linear ? "N s/m" : "N m s/rad";
}

}  // namespace

std::string Controller::set_gain(const std::string& kind, int axis, double value) {
  if (axis < 0 || axis >= kAxes) return "axis out of range";
  Vector6* gains = kind == "kp" ? &s_.gains.kp : kind == "ki" ? &s_.gains.ki : kind == "kd" ? &s_.gains.kd : nullptr;
  const Vector6* base = kind == "kp"   ? &configured_gains_.kp
                        : kind == "ki" ? &configured_gains_.ki
                                       : &configured_gains_.kd;
  if (!gains) return "unknown gain '" + kind + "' (kp, ki or kd)";
  if (!std::isfinite(value) || value < 0) return "a gain must be finite and not negative";
  const double lo = (*base)[axis] * s_.gain_change_min_factor, hi = (*base)[axis] * s_.gain_change_max_factor;
  if (value < lo || value > hi)
    return fmt::format("{:g} is outside the allowed range [{:g}, {:g}] {} ({}x to {}x the installation's {:g})", value, lo,
                       hi, gain_unit(kind, axis), s_.gain_change_min_factor, s_.gain_change_max_factor, (*base)[axis]);
  (*gains)[axis] = value;
  return "";
}

void Controller::set_estimator_enabled(bool on) {
  if (on != s_.estimator_enabled) estimator_.reset();
  s_.estimator_enabled = on;
}

// What is wrong with an engaged section, in the order an operator must act on it: silence (its host or link),
// then its own fault or fail-safe, then a section that is fine but no longer drives (its drives switched off under
// the mover, or a self-test started): each is a current the mover no longer gets.
Shutoff Controller::section_failure(size_t k, bool silent) const {
  if (silent) return Shutoff::kSectionSilent;
  if (reports_[k] == SectionReport::kFault) return Shutoff::kSectionFault;
  // Fail-safe, after it has followed the targets: it failed. Before, it is the state it rests in until the first
  // targets with enable high resume it, and it has the report timeout to say so (as idle below).
  if (reports_[k] == SectionReport::kFailsafe && (followed_[k] || engaged_cycles_[k] > s_.safety.section_silent_cycles))
    return Shutoff::kSectionFault;
  if (!drives_enabled_[k]) return Shutoff::kSectionNotDriving;
  // Idle or in its self-test: after it has followed the targets, it stopped; before, its first report since them
  // may still be on its way (a loaded host took 11 ms at a lift), and it has the report timeout to send it.
  const bool not_following = reports_[k] == SectionReport::kIdle || reports_[k] == SectionReport::kSelfTest;
  if (not_following && (followed_[k] || engaged_cycles_[k] > s_.safety.section_silent_cycles))
    return Shutoff::kSectionNotDriving;
  return Shutoff::kNone;
}

void Controller::trip(Shutoff reason, int section) {
  if (out_.state == ControllerState::kShutOff) return;
  out_.state = ControllerState::kShutOff;
  landing_ = false;
  out_.shutoff = reason;
  out_.shutoff_section = section;
  out_.shutoff_now = true;
}

void Controller::zero_outputs() {
  out_.error.setZero();
  out_.effort_p.setZero();
  out_.effort_i.setZero();
  out_.effort_d.setZero();
  out_.effort_ff.setZero();
  out_.wrench_in_global.setZero();
  out_.wrench_in_mover.setZero();
  out_.allocation.current_a.setZero();
  out_.allocation.achieved.setZero();
  out_.allocation.saturated = 0;
  out_.active.count = 0;
  out_.active.coils.count = 0;
  out_.max_abs_current_a = 0;
  out_.coil_power_w = 0;
}

void Controller::plan_sections(bool energise) {
  for (size_t k = 0; k < commands_.size(); ++k) {
    bool has_active = false;
    if (energise)
      for (int i = 0; i < out_.active.count && !has_active; ++i) has_active = out_.active.section_id[i] == section_ids_[k];
    SectionCommand& c = commands_[k];
    if (has_active) {
      c.publish = c.enable = true;
      engaged_cycles_[k] = engaged_[k] ? engaged_cycles_[k] + 1 : 1;
      if (!engaged_[k]) followed_[k] = false;
      engaged_[k] = true;
      release_left_[k] = kReleaseCycles;
    } else if (engaged_[k] || release_left_[k] > 0 || reports_[k] == SectionReport::kFailsafe) {
      // Left behind, or the controller stopped: 0 A and enable low. A fail-safe section, which resumes only on
      // enable after a disable (drive/section_controller), hears it for as long as it reports fail-safe: the few a
      // reset sends can go unheard by a section whose link has just come back.
      engaged_[k] = false;
      engaged_cycles_[k] = 0;
      followed_[k] = false;
      c.publish = true;
      c.enable = false;
      if (release_left_[k] > 0) --release_left_[k];
    } else {
      c.publish = c.enable = false;
    }
  }
}

void Controller::run_pids(const Vector6& x, const Vector6& d_rate, const Vector6& r) {
  out_.error = r - x;
  for (int a = 0; a < kAxes; ++a) {
    const double ki = (ki_enabled_ || a == kZ) ? s_.gains.ki[a] : 0.0;
    integral_[a] += ki * out_.error[a] * s_.period_s;  // held, not lost, while ki is off
  }
  out_.effort_p = s_.gains.kp.cwiseProduct(out_.error);
  out_.effort_i = integral_;
  out_.effort_d = s_.gains.kd.cwiseProduct(d_rate);
}

void Controller::allocate(const Vector6& pose) {
  const Eigen::Matrix3d r = mf::geometry::rotation_xyz(pose[kAlpha], pose[kBeta], pose[kGamma]);
  out_.wrench_in_global = out_.effort_p + out_.effort_i + out_.effort_d + out_.effort_ff;
  out_.wrench_in_mover.head<3>() = r.transpose() * out_.wrench_in_global.head<3>();  // eq. 4.7
  out_.wrench_in_mover.tail<3>() = r.transpose() * out_.wrench_in_global.tail<3>();
  mf::magnetics::MoverPoseInGlobal p;
  p.position_m = pose.head<3>();
  p.alpha_rad = pose[kAlpha];
  p.beta_rad = pose[kBeta];
  p.gamma_rad = pose[kGamma];
  mf::magnetics::harmonic_wrench_matrix(*model_, p, out_.active.coils, gamma_);  // eq. 4.5
  out_.allocation = allocator_.allocate(gamma_, out_.active.count, out_.wrench_in_mover);  // eq. 4.6, 4.8-4.10
  out_.max_abs_current_a = 0;
  out_.coil_power_w = 0;
  for (int i = 0; i < out_.active.count; ++i) {
    const double a = out_.allocation.current_a[i];
    out_.max_abs_current_a = std::max(out_.max_abs_current_a, std::abs(a));
    out_.coil_power_w += a * a * s_.coil_resistance_ohm;
  }
}

const ControllerOutputs& Controller::update(const ControllerInputs& in) {
  ++out_.cycle;
  out_.shutoff_now = false;
  out_.landed_now = false;
  out_.reference_refused = false;

  // The boundary: a pose that is not finite is no pose; yaw unwrapped (Algorithm 4.2).
  const bool pose_ok = in.pose_valid && in.pose.allFinite();
  if (pose_ok) {
    out_.measured = in.pose;
    out_.measured[kGamma] = yaw_.update(in.pose[kGamma]);
    if (!have_frame_ || in.frame != last_frame_) {
      cycles_since_new_frame_ = 0;
      last_frame_ = in.frame;
      have_frame_ = true;
    } else {
      ++cycles_since_new_frame_;
    }
  } else {
    ++cycles_since_new_frame_;
  }
  if (in.reference_valid) {
    const bool inside = std::abs(in.reference[kX]) <= s_.travel_limit_x_m && std::abs(in.reference[kY]) <= s_.travel_limit_y_m;
    if (in.reference.allFinite() && in.reference_velocity.allFinite() && in.feedforward.allFinite() && inside) {
      last_reference_ = in.reference;
      last_velocity_ = in.reference_velocity;
      last_feedforward_ = in.feedforward;
      have_reference_ = true;
    } else {
      out_.reference_refused = true;  // the last good reference is held
    }
  }
  out_.reference_used = last_reference_;
  // eq. 4.11-4.16; the height is looked up again only when the reference moved (a search over every coil).
  if (last_reference_[kX] != height_x_ || last_reference_[kY] != height_y_ || !height_known_) {
    height_x_ = last_reference_[kX];
    height_y_ = last_reference_[kY];
    reference_height_m_ = map_->height_at(height_x_, height_y_);
    height_known_ = true;
  }
  out_.reference_used[kZ] += reference_height_m_;
  if (landing_ && out_.state == ControllerState::kActive) land_step();

  if (out_.state != ControllerState::kActive) {
    zero_outputs();
    plan_sections(false);
    return out_;
  }
  for (size_t k = 0; k < commands_.size(); ++k) {
    const bool silent = cycles_since_report_[k]++ > s_.safety.section_silent_cycles;
    if (!engaged_[k] || engaged_cycles_[k] <= kSectionEngageGraceCycles) continue;
    if (const Shutoff why = section_failure(k, silent); why != Shutoff::kNone) {
      trip(why, section_ids_[k]);
      break;
    }
  }
  SafetyInputs si;
  si.pose_valid = pose_ok;
  si.pose_stale = in.pose_stale;
  si.cycles_since_new_frame = cycles_since_new_frame_;
  si.measured = &out_.measured;
  si.reference = &out_.reference_used;
  si.reference_velocity = &last_velocity_;
  if (out_.state == ControllerState::kActive) {
    SafetyVerdict v = safety_.check(si);  // pose and errors first: nothing below runs on a bad pose
    if (v.reason == Shutoff::kNone) {
      const DerivativeOutput& d = derivative_.update(out_.reference_used, out_.measured, last_frame_);
      Vector6 d_rate = d.filtered;
      out_.controlled = out_.measured;
      if (s_.estimator_enabled) {  // §7.1: the estimate drives P and I, its velocity D, with no extra filter
        const EstimatorOutput& e = estimator_.update(out_.measured, d.measurement_rate);
        out_.controlled = e.position;
        d_rate = Derivative::remove_kick(d.reference_rate - e.velocity, e.velocity, s_.derivative.kick_threshold, nullptr);
      }
      selector_.select(out_.controlled[kX], out_.controlled[kY], out_.controlled[kGamma], out_.active);
      out_.coils_out_of_range = safety_.coils_out_of_range(out_.measured, out_.active);
      if (out_.coils_out_of_range > s_.safety.max_coils_out_of_range) {
        v.reason = Shutoff::kCoilsOutOfRange;
        v.value = out_.coils_out_of_range;
      } else {
        run_pids(out_.controlled, d_rate, out_.reference_used);
        estimator_.push_pd_effort(out_.effort_p + out_.effort_d);
        out_.effort_ff = last_feedforward_;
        out_.effort_ff[kZ] += s_.fz_bias_n;  // §4.1: F_z,bias = m g
        allocate(out_.controlled);
        if (out_.allocation.status == AllocationStatus::kSingular) v.reason = Shutoff::kAllocation;
      }
    }
    if (v.reason != Shutoff::kNone) {
      trip(v.reason);
      out_.shutoff_value = v.value;
    }
  }
  out_.ki_enabled = ki_enabled_;
  if (out_.state != ControllerState::kActive) {
    zero_outputs();
    plan_sections(false);
    return out_;
  }
  plan_sections(true);
  return out_;
}

}  // namespace mf::control
