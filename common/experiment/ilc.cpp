// §7.3-7.4: iterative learning on the x ramp and the circle, on top of the state estimator.
#include <cmath>

#include <fmt/format.h>

#include "common/experiment/lab.hpp"
#include "common/experiment/registry.hpp"
#include "common/planner/from_config.hpp"

namespace mf::experiment {

namespace {

using mf::planner::Trajectory;

// The reference a planner (the same core, apart from the loop's) gives for goals along x: there and back.
Trajectory x_ramp_trajectory(const mf::config::Installation& inst, const mf::planner::Vector6& start, double travel) {
  mf::planner::Planner p;
  p.configure(mf::planner::planner_config(inst));
  p.reset(start);
  Trajectory t;
  t.step_s = p.config().step_s;
  for (const double x : {travel, -travel}) {
    auto g = p.output().position;
    g[0] = x;
    if (auto v = p.goal(g, {true, false, false, false, false, false}); !v.accepted)
      throw std::runtime_error("x ramp refused: " + v.reason);
    do {
      const auto& out = p.update({});
      t.position.push_back(out.position);
    } while (p.mode() != mf::planner::Mode::kIdle);
    for (int k = 0; k < 300; ++k) t.position.push_back(p.update({}).position);  // rest at the end
  }
  t.feedforward.assign(t.size(), mf::planner::Vector6::Zero());
  return t;
}

Trajectory circle_trajectory(const mf::config::Installation& inst, const mf::planner::Vector6& start, double radius,
                             double speed) {
  mf::planner::Planner p;
  p.configure(mf::planner::planner_config(inst));
  p.reset(start);
  mf::planner::ShapeRequest q;
  q.kind = mf::planner::ShapeRequest::kCircle;
  q.radius_x_m = q.radius_y_m = radius;
  q.speed_m_per_s = speed;
  q.acceleration_m_per_s2 = 2.5;
  q.loops = 3;
  if (auto v = p.shape(q, true); !v.accepted) throw std::runtime_error("circle refused: " + v.reason);
  while (p.mode() != mf::planner::Mode::kIdle) p.update({});
  auto t = p.take_recording();
  if (!t) throw std::runtime_error("the planner kept no recording of the circle");
  return *t;
}

struct Iteration {
  size_t first = 0, last = 0;
};

// Plays `t` with learning for `iterations` runs; the sample ranges of each run.
std::vector<Iteration> learn(Lab& lab, Trajectory t, int iterations) {
  auto& loop = lab.loop();
  if (auto v = loop.planner().play(std::move(t), iterations); !v.accepted) throw std::runtime_error("play refused: " + v.reason);
  std::vector<Iteration> runs(static_cast<size_t>(iterations));
  int current = 0;
  const double until = loop.time_s() + 3600;
  while (loop.planner().mode() != mf::planner::Mode::kIdle && loop.time_s() < until && !lab.failed()) {
    loop.step();
    const int it = loop.planner().iteration();
    const bool playing = loop.planner().mode() == mf::planner::Mode::kPlaying;
    if (playing && it >= 1 && it <= iterations) {
      auto& r = runs[static_cast<size_t>(it - 1)];
      if (it != current) {
        r.first = loop.samples().size() - 1;
        current = it;
        lab.progress(fmt::format("ilc: iteration {} of {}", it, iterations));
      }
      r.last = loop.samples().size();
    }
  }
  if (lab.failed()) throw std::runtime_error("ILC run failed at iteration " + std::to_string(current) + ": " + lab.failure());
  return runs;
}

Samples slice(const Samples& s, const Iteration& r) { return Samples(s.begin() + r.first, s.begin() + r.last); }

}  // namespace

void ilc(Lab& lab) {
  const bool floor = lab.is("magfloor-camera");
  const std::vector<int> reported = floor ? std::vector<int>{1, 5, 10, 15} : std::vector<int>{1, 3, 10};
  const int iterations = lab.context().iterations > 0 ? lab.context().iterations : reported.back();
  const std::vector<double> ramp_thesis = floor ? std::vector<double>{0.317, 0.320, 0.274, 0.251}
                                                : std::vector<double>{4.862, 2.153, 0.397};
  const std::vector<double> circle_thesis = floor ? std::vector<double>{1.243, 1.066, 0.934, 0.782}
                                                  : std::vector<double>{2.991, 1.226, 0.400};
  const double speed = 0.5;
  const double circle_speed = floor ? 0.5 : 0.3;
  const double radius = floor ? 0.497 : 0.120;
  lab.set("planner.max_speed_m_per_s", speed);
  lab.set("planner.acceleration_m_per_s2", 2.5);

  for (const bool is_circle : {false, true}) {
    const std::string what = is_circle ? "circle" : "xramp";
    auto& loop = lab.levitate(true);
    // 0.1 mm inside the travel limit: the learned trajectory is checked point by point against it, rounding included.
    const double travel = lab.installation().stator().travel_limit_x_m() - 1e-4;
    lab.goal_xy(-(is_circle ? radius : travel), 0);
    if (!lab.run_until_idle(30, 0.5)) throw std::runtime_error("on the way to the start: " + lab.failure());
    const auto start = loop.planner().output().position;
    Trajectory t = is_circle ? circle_trajectory(lab.installation(), start, radius, circle_speed)
                             : x_ramp_trajectory(lab.installation(), start, travel);
    const auto runs = learn(lab, std::move(t), iterations);
    const auto& s = loop.samples();
    std::vector<std::string> plotted;
    for (int k = 1; k <= iterations; ++k) {
      const auto& r = runs[static_cast<size_t>(k - 1)];
      // With the estimator, the error against the reference 7 ms before (§7.2), over the constant-speed part
      // (x ramp) or the middle loop (circle).
      double mae;
      if (is_circle) {
        const size_t n = r.last - r.first;
        mae = mean_abs_xy(s, r.first + n / 3, r.first + 2 * n / 3, 7);
      } else {
        mae = mean_abs(s, r.first, r.last, measured(0), reference(0), 7, at_constant_speed(s, speed));
      }
      double published = kNaN;
      for (size_t j = 0; j < reported.size(); ++j)
        if (reported[j] == k) published = is_circle ? circle_thesis[j] : ramp_thesis[j];
      lab.metric(fmt::format("mae_{}_mm_{}_iteration_{}", is_circle ? "xy" : "x", what, k), mae * 1e3, published);
      // Fig. 7.10 and 7.14's measure: the whole x ramp, accelerations included.
      if (!is_circle)
        lab.metric(fmt::format("mae_x_mm_xramp_whole_iteration_{}", k),
                   mean_abs(s, r.first, r.last, measured(0), reference(0), 7) * 1e3);
      if (k == 1 || k == iterations || std::find(reported.begin(), reported.end(), k) != reported.end()) {
        plotted.push_back(fmt::format("{}-iteration-{}", what, k));
        lab.result_run(plotted.back(), slice(s, r));
      }
    }
    lab.plot("ilc_" + what + (is_circle ? "_xy" : "_axes"), is_circle ? "xy" : "axes", plotted,
             fmt::format("ILC on the {} at {:.0f} mm/s", is_circle ? "circle" : "x ramp", (is_circle ? circle_speed : speed) * 1e3));
  }
  lab.note(fmt::format("{} iterations with the state estimator on (§7.3); eq. 7.3 with Table 7.1's gains{}; the x ramp "
                       "goes there and back over the travel at 500 mm/s, the circle is three loops; each run starts "
                       "from rest at the start (planner.ilc.dwell_s). mae_x_mm_xramp_iteration_* is over the "
                       "constant-speed parts, as the thesis's figures; *_whole_* over the whole ramp (Fig. 7.10, 7.14).",
                       iterations, floor ? " and the 10 Hz FFT filter" : ""));
}

}  // namespace mf::experiment
