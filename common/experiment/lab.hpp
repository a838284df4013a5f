#pragma once
// What every experiment does with the harness: the installation with the experiment's settings, a levitating loop,
// goals and shapes given as the operator gives them, runs recorded, failures noticed. Internal to the experiments.
#include <memory>
#include <string>

#include "common/experiment/experiments.hpp"
#include "common/experiment/metrics.hpp"

namespace mf::experiment {

inline constexpr double kDeg = 3.14159265358979323846 / 180;

// In contact with the cover sheet this long without a break, the mover has landed: a run fails. A shorter touch is
// a scrape the z loop lifts it off again (the longest these experiments saw was 29 ms, against the z loop's
// 150 ms natural period, sqrt(kp_z / m) from Table 4.1); it is counted and reported, not failed, because the
// thesis's own criterion for a run is a shut-off or a tripped supply (§7.2), which a scrape does not cause.
inline constexpr double kLandedAfterS = 0.05;

class Lab {
 public:
  Lab(const ExperimentContext& c, ExperimentResult& r);
  ~Lab();

  // A schema parameter for this experiment (validated as at load); throws std::invalid_argument if refused.
  void set(const std::string& path, double value);
  const mf::config::Installation& installation() const { return inst_; }
  const std::string& name() const { return inst_.name(); }
  bool is(const char* installation) const { return inst_.name() == installation; }
  double mass_kg() const { return inst_.movers(0).mass_kg(); }

  // A fresh loop lifted off, integrators on, settled for `settle_s`, its record cleared.
  mf::harness::ClosedLoop& levitate(bool estimator = false, double settle_s = 1.0);
  mf::harness::ClosedLoop& loop() { return *loop_; }

  // A goal in the axes given (the others kept); throws std::runtime_error if the planner refuses it.
  void goal(int axis, double value);
  void goal_xy(double x_m, double y_m);
  void shape(const mf::planner::ShapeRequest& request);
  // Steps until the planner is idle again (or `max_s`), then `settle_s` more. False if the loop failed.
  bool run_until_idle(double max_s, double settle_s = 0);
  bool run_for(double s);
  // run_for that throws std::runtime_error with the failure and the simulated time when the loop fails.
  void hold(double s);
  // Shut off, a supply tripped, or the mover landed on the stator while levitating (kLandedAfterS).
  bool failed() const;
  std::string failure() const;

  void keep_run(const std::string& label);  // the loop's record so far becomes a run
  void keep_failed_run();  // the loop's record, if there is a loop, as "at-failure"
  void result_run(const std::string& label, Samples samples);
  // A figure: `kind` "axes" (six stacked axes against time) or "xy", of the runs named, overlaid.
  void plot(const std::string& file_stem, const std::string& kind, std::vector<std::string> runs, const std::string& title);
  void metric(const std::string& name, double ours, double thesis = kNaN);
  void note(const std::string& text);
  void progress(const std::string& text) const;
  const ExperimentContext& context() const { return c_; }

 private:
  void finish_loop();
  const ExperimentContext& c_;
  ExperimentResult& r_;
  mf::config::Installation inst_;
  std::unique_ptr<mf::harness::ClosedLoop> loop_;
};

}  // namespace mf::experiment
