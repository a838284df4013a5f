#pragma once
// The planner's core (thesis §3.2 and Appendix A): turns goals, shapes and trajectory files into the 1 kHz 6-D
// reference, checks every request against the stator's limits before anything moves, and learns feed-forward
// efforts over repeated runs of a trajectory (§7.3). One update() a step; DDS-free and allocation-free on that
// path (a played trajectory's measurements go into storage reserved when it starts).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/planner/ilc.hpp"
#include "common/planner/shapes.hpp"
#include "common/planner/trajectory.hpp"
#include "common/planner/types.hpp"
#include "common/planner/vector_ramp.hpp"
#include "common/stator/coil_map.hpp"

namespace mf::planner {

struct PlannerConfig {
  double step_s = 0.001;
  double max_step_m = 0.002;          // §3.2 "Max Step": smaller goals are sent as steps
  double max_step_rad = 0.0174532925;
  double xy_speed_m_per_s = 0.3, xy_acceleration_m_per_s2 = 2.5;   // §6.4
  double z_speed_m_per_s = 0.01, z_acceleration_m_per_s2 = 0.1;
  double rotation_speed_rad_per_s = 1.308996939, rotation_acceleration_rad_per_s2 = 1.308996939;  // 75 deg/s
  double travel_x_m = 0.120, travel_y_m = 0.120;  // |x|, |y| of the mover centre (§6.4 buffers)
  double z_min_m = 0.0045, z_max_m = 0.0075;      // §6.4: levitation heights supported
  double tilt_max_rad = 0.0104719755;             // §6.4: about +-0.6 deg of roll and pitch
  IlcSettings ilc;
  // true: the ILC update runs inside update() (the in-process harness, tests). false: a learning run ends in
  // Mode::kLearning, holding the reference, until the caller has run the update off the real-time thread
  // (take_learning_run / resume_learning).
  bool inline_ilc = true;
};

enum class Mode { kIdle, kMoving, kShape, kApproach, kPlaying, kLearning };

struct ShapeRequest {
  enum Kind { kCircle, kEllipse, kFigureEight, kRectangle } kind = kCircle;
  double radius_x_m = 0.12, radius_y_m = 0.12;   // circle, ellipse, figure-eight
  double width_m = 0.24, height_m = 0.24;        // rectangle and square (signed: the direction of the first sides)
  double speed_m_per_s = 0.1;
  double acceleration_m_per_s2 = 2.5;
  int loops = 1;
  // Centred on this point (cx, cy): the planner first ramps to the shape's start, its left point (a rectangle's
  // lower left corner). Not centred: it starts where the mover is.
  bool centred = false;
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
};

struct Verdict {
  bool accepted;
  std::string reason;  // why refused, or what will happen
};

// A measured pose older than this is no measurement for ILC: the planner's inputs say no pose.
inline constexpr int64_t kPoseFreshNs = 20'000'000;

struct PlannerInputs {
  bool pose_valid = false;             // a fresh measured pose this step
  Vector6 measured = Vector6::Zero();  // the measured pose, for ILC
  // The mover does not levitate (mf/controller/state): an idle reference waits where the mover rests (its x, y and
  // yaw, at the reference's height), so that enabling the controller lifts it there and not towards the last goal.
  bool follow_resting_mover = false;
};

struct PlannerOutput {
  uint64_t step = 0;
  Vector6 position = Vector6::Zero();
  Vector6 velocity = Vector6::Zero();
  Vector6 feedforward = Vector6::Zero();
  Mode mode = Mode::kIdle;
  bool log_run = false;  // "Log Path": true while a shape or trajectory runs (§3.2)
  uint32_t run_id = 0;
};

class Planner {
 public:
  void configure(const PlannerConfig& config);
  const PlannerConfig& config() const { return config_; }
  // The measured coil heights (§4.4.2): ILC compares the z reference with the measured z less the coil height at
  // the reference's x-y (the estimated levitation gap). Null: heights taken as zero.
  void set_coil_heights(const mf::stator::CoilMap* map) { coil_heights_ = map; }
  // The current reference becomes `pose`, at rest.
  void reset(const Vector6& pose);

  // A goal for the axes whose mask is set; within max step it is a step, beyond it a ramp (§3.2).
  Verdict goal(const Vector6& target, const std::array<bool, 6>& mask);
  // With `record`, the reference of the run is kept (take_recording()).
  Verdict shape(const ShapeRequest& request, bool record);
  // Plays a trajectory (ramping to its first point first); with learn_iterations > 0 it is run that many times,
  // the feed-forward updated by ILC after each run.
  Verdict play(Trajectory trajectory, int learn_iterations);
  // The same without allocating on the caller's real-time thread: a record buffer reserved by the caller, and the
  // trajectory and a measurement buffer of its size, swapped in when accepted (the caller frees what comes back).
  Verdict shape(const ShapeRequest& request, Trajectory* record_buffer);
  Verdict play(Trajectory& trajectory, std::vector<Vector6>& measurement_buffer, int learn_iterations);
  // Storage a run of this request needs, to reserve it off the real-time thread.
  static size_t record_steps(const ShapeRequest& request, double step_s);
  // Ends whatever runs: the reference decelerates to rest where it is.
  void stop();

  const PlannerOutput& update(const PlannerInputs& inputs);

  Mode mode() const { return out_.mode; }
  const PlannerOutput& output() const { return out_; }
  int iteration() const { return iteration_; }          // learning run under way, 1-based; 0 when not learning
  int iterations_total() const { return iterations_total_; }
  // With inline_ilc false: a learning run has ended and waits for its ILC update.
  bool learning_update_pending() const { return out_.mode == Mode::kLearning && !handed_out_; }
  // Swaps the finished run (trajectory and measurements) out to the caller, who runs ilc_update on them.
  void take_learning_run(Trajectory& trajectory, std::vector<Vector6>& measured);
  // Swaps the updated trajectory back in and goes on with the next run (or ends learning).
  void resume_learning(Trajectory& trajectory, std::vector<Vector6>& measured, const IlcSummary& summary);
  // Filled when a learning run ends; taken (cleared) by the caller.
  std::optional<IlcSummary> take_iteration_summary();
  // The reference of a recorded shape, once it has ended; taken by the caller.
  std::optional<Trajectory> take_recording();
  // The trajectory with its learned efforts, once learning has ended.
  std::optional<Trajectory> take_learned();
  // Why a learning run was abandoned (the measured pose went away); taken by the caller. The text is made there,
  // off the real-time thread.
  struct Abort {
    int run;
    int missing_steps;
    std::string reason() const;
  };
  std::optional<Abort> take_abort();

 private:
  Verdict check_pose(const Vector6& p) const;
  Verdict check_box(double x0, double x1, double y0, double y1) const;
  Verdict check_play(const Trajectory& t) const;
  void start_run();
  void begin_shape();
  void begin_ramps_to(const Vector6& target, const std::array<bool, 6>& mask);
  void step_ramps();
  void finish_playback();
  void idle_here();  // every ramp at rest on the current reference
  void after_learning_update();
  void approach_run_start();  // ramps to the trajectory's start, then the run (after a dwell when learning)

  PlannerConfig config_;
  PlannerOutput out_;
  VectorRamp<2> xy_;
  std::array<VectorRamp<1>, 4> single_;  // z, alpha, beta, gamma
  bool ramping_ = false;

  std::optional<Ellipse> ellipse_;
  std::optional<FigureEight> eight_;
  std::vector<Eigen::Vector2d> corners_;
  size_t corner_ = 0;
  double shape_t_ = 0;
  bool shape_after_approach_ = false;  // a centred shape: kApproach ramps to its start first
  double rectangle_speed_ = 0, rectangle_acceleration_ = 0;
  Vector6 shape_origin_ = Vector6::Zero();
  bool recording_ = false;
  Trajectory record_;
  std::optional<Trajectory> recorded_;

  Trajectory playing_;
  size_t play_index_ = 0;
  std::vector<Vector6> measured_;
  int iteration_ = 0, iterations_total_ = 0;
  std::optional<IlcSummary> summary_;
  bool handed_out_ = false;
  bool pose_valid_ = false;     // the last update's input
  int dwell_left_ = 0;  // steps still to rest at the start before the next learning run
  int pose_missing_steps_ = 0;  // consecutive steps of a learning run without a measured pose
  std::optional<Abort> aborted_;
  const mf::stator::CoilMap* coil_heights_ = nullptr;
  std::optional<Trajectory> learned_;
};

const char* mode_name(Mode mode);

}  // namespace mf::planner
