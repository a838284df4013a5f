// Chapter 6's small-motion experiments: precision (§6.1, Table 6.1), latency (§6.2), step responses (§6.3).
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "common/experiment/lab.hpp"
#include "common/experiment/registry.hpp"

namespace mf::experiment {

namespace {

constexpr const char* kAxisNames[] = {"x", "y", "z", "alpha", "beta", "gamma"};
// Metric units: mm for translations, degrees for rotations.
double in_unit(int axis, double v) { return axis < 3 ? v * 1e3 : v / kDeg; }
std::string unit(int axis) { return axis < 3 ? "mm" : "deg"; }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? kNaN : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct AxisRow {
  double v[6];
};

}  // namespace

// §6.1: small steps in each axis separately (Fig. 6.1-6.3), sigma of the error per axis over its trial.
void precision(Lab& lab) {
  // The thesis's step sizes: lasers 0.005 mm / 0.002 deg; cameras on the prototype 0.01 mm, 0.005 deg in alpha and
  // beta, 0.002 deg in gamma; the MagFloor 0.03 mm / 0.01 deg.
  AxisRow step{}, sigma{};
  if (lab.is("prototype64-laser")) {
    step = {{5e-6, 5e-6, 5e-6, 0.002 * kDeg, 0.002 * kDeg, 0.002 * kDeg}};
    sigma = {{0.00187, 0.00180, 0.00181, 0.00063, 0.00070, 0.00069}};
  } else if (lab.is("prototype64-camera")) {
    step = {{1e-5, 1e-5, 1e-5, 0.005 * kDeg, 0.005 * kDeg, 0.002 * kDeg}};
    sigma = {{0.00256, 0.00256, 0.00361, 0.00116, 0.00107, 0.00064}};
  } else {
    step = {{3e-5, 3e-5, 3e-5, 0.01 * kDeg, 0.01 * kDeg, 0.01 * kDeg}};
    sigma = {{0.0113, 0.0106, 0.0109, 0.00476, 0.00488, 0.00325}};
  }
  auto& loop = lab.levitate(false, 10.0);  // the integrators settle (kp / ki is about 2 s in x)
  double ours[6], ours_true[6];
  for (int a = 0; a < 6; ++a) {
    lab.progress(fmt::format("precision: {} steps", kAxisNames[a]));
    const size_t first = loop.samples().size();
    const double base = loop.planner().output().position[a];
    lab.hold(0.5);
    for (const double k : {1.0, 0.0, -1.0, 0.0}) {
      lab.goal(a, base + k * step.v[a]);
      lab.hold(1.0);
    }
    const size_t last = loop.samples().size();
    ours[a] = standard_deviation(loop.samples(), first, last, measured(a), reference_used(a));
    ours_true[a] = standard_deviation(loop.samples(), first, last, truth(a), reference_used(a));
  }
  for (int a = 0; a < 6; ++a)
    lab.metric(fmt::format("sigma_{}_{}", kAxisNames[a], unit(a)), in_unit(a, ours[a]), sigma.v[a]);
  for (int a = 0; a < 6; ++a)
    lab.metric(fmt::format("three_sigma_{}_{}", kAxisNames[a], unit(a)), 3 * in_unit(a, ours[a]), 3 * sigma.v[a]);
  for (int a = 0; a < 6; ++a)
    lab.metric(fmt::format("true_sigma_{}_{}", kAxisNames[a], unit(a)), in_unit(a, ours_true[a]));
  lab.keep_run("precision");
  lab.plot("precision_axes", "axes", {"precision"}, "small steps in each axis in turn (Fig. 6.1-6.3)");
  lab.note("sigma of the measured pose less the reference over each axis's trial (0.5 s hold, then +s, 0, -s, 0 for "
           "1 s each), as Table 6.1; true_sigma_* is the same for the plant's true pose, which the thesis could not see.");
}

// §6.2: 1, 4 and 8 mm steps in x; the time to move 1/80 of the step less eq. 6.2's time under kp * step alone.
void latency(Lab& lab) {
  lab.set("planner.max_step_m", 0.01);  // the steps are steps, not ramps
  const bool laser = lab.is("prototype64-laser");
  const double thesis[3] = {laser ? 6.1 : 7.1, laser ? 6.5 : 7.4, laser ? 6.8 : 8.2};
  const double thesis_change[3] = {1.1, 4.2, 8.0};
  auto& loop = lab.levitate();
  const double kp = loop.controller().settings().gains.kp[0];
  const double x0 = loop.planner().output().position[0];
  const double sizes[3] = {0.001, 0.004, 0.008};
  for (int k = 0; k < 3; ++k) {
    lab.progress(fmt::format("latency: {:.0f} mm steps", sizes[k] * 1e3));
    loop.clear_samples();
    // Three steps up, each from 2 s at rest (the down step between them is not timed: the mover must be still
    // when the step comes, as the threshold is 1/80 of the step); the median is reported.
    std::vector<double> measured_ms, true_ms, change_a(3);
    for (int n = 0; n < 3; ++n) {
      lab.hold(2.0);
      const auto& s = loop.samples();
      const size_t at = s.size();
      double level = 0, level_true = 0;
      for (size_t i = at - 100; i < at; ++i) {
        level += s[i].measured[0] / 100;
        level_true += s[i].truth[0] / 100;
      }
      const mf::control::CurrentVector before = loop.controller().output().allocation.current_a;
      lab.goal(0, x0 + sizes[k]);
      lab.hold(0.002);  // the step's first cycles: the P effort alone, the mover not yet moved
      const auto& after = loop.controller().output().allocation;
      change_a[n] = (after.current_a - before).head(loop.controller().output().active.count).cwiseAbs().maxCoeff();
      lab.hold(0.498);
      measured_ms.push_back(1e3 * latency_s(s, at, s.size(), measured(0), level, sizes[k], kp, lab.mass_kg()));
      true_ms.push_back(1e3 * latency_s(s, at, s.size(), truth(0), level_true, sizes[k], kp, lab.mass_kg()));
      lab.goal(0, x0);
    }
    lab.hold(1.0);
    lab.progress(fmt::format("  {:.0f} mm: {:.2f} {:.2f} {:.2f} ms", sizes[k] * 1e3, measured_ms[0], measured_ms[1], measured_ms[2]));
    lab.metric(fmt::format("latency_{:.0f}mm_ms", sizes[k] * 1e3), median(measured_ms), thesis[k]);
    lab.metric(fmt::format("true_latency_{:.0f}mm_ms", sizes[k] * 1e3), median(true_ms));
    // §6.2: "about a 1.1 A, 4.2 A and 8.0 A change in the current of some coils".
    lab.metric(fmt::format("current_change_{:.0f}mm_a", sizes[k] * 1e3), median(change_a), thesis_change[k]);
    lab.keep_run(fmt::format("steps-{:.0f}mm", sizes[k] * 1e3));
  }
  lab.plot("latency_axes", "axes", {"steps-1mm", "steps-4mm", "steps-8mm"}, "1, 4 and 8 mm steps in x (§6.2)");
  lab.metric("theory_time_ms", 1e3 * latency_theory_s(kp, lab.mass_kg()));
  lab.note(fmt::format("kp = {:g} N/m and m = {:g} kg (the installation's); the measured pose is the fused pose the "
                       "controller sees, as the thesis logged it; true_latency_* times the plant's true pose, so the "
                       "difference is the sensing delay.", kp, lab.mass_kg()));
  if (lab.is("magfloor-camera"))
    lab.note("§6.2: the MagFloor's latency is the 64 coils' with cameras (same hardware); those are the thesis column.");
}

namespace {

struct StepThesis {
  double rise_s, settle_s, overshoot_pct;
  std::vector<std::pair<int, double>> disturbance = {};  // axis, the thesis's +- band in mm or deg
};

// Four steps (up, down, up, down, §6.3) of `size` in `axis`, 1.5 s each; the metrics are their averages.
void step_test(Lab& lab, int axis, double size, const StepThesis& thesis) {
  if (axis < 3) lab.set("planner.max_step_m", std::max(0.002, 1.25 * size));
  else lab.set("planner.max_step_rad", 1.25 * size);
  auto& loop = lab.levitate(false, 1.5);
  if (axis == 2 && lab.is("magfloor-camera")) {
    // §6.3: on the MagFloor some steps were taken 0.5 mm lower (the same gap to its thinner cover sheet); a 7 mm
    // gap over its highest coils would leave the model's cz range.
    lab.goal(2, loop.planner().output().position[2] - 0.0005);
    lab.hold(1.5);
  }
  const double base = loop.planner().output().position[axis];
  double rise = 0, settle = 0, overshoot = 0;
  int settled = 0;
  double disturbance[6] = {};
  for (int k = 0; k < 4; ++k) {
    const size_t at = loop.samples().size();
    const double from = k % 2 ? base + size : base, to = k % 2 ? base : base + size;
    const double before = loop.controller().output().reference_used[axis];  // the controller's, before the step
    lab.goal(axis, to);
    lab.hold(1.5);
    const auto& s = loop.samples();
    const auto r = step_response(s, at, s.size(), measured(axis), before, before + (to - from));
    rise += r.rise_time_s / 4;
    overshoot += r.overshoot_pct / 4;
    if (!std::isnan(r.settling_time_s)) {
      settle += r.settling_time_s;
      ++settled;
    }
    for (int b = 0; b < 6; ++b)
      if (b != axis) disturbance[b] = std::max(disturbance[b], max_deviation(s, at, s.size(), measured(b)));
  }
  lab.metric("rise_time_s", rise, thesis.rise_s);
  lab.metric("settling_time_s", settled == 4 ? settle / 4 : kNaN, thesis.settle_s);
  lab.metric("overshoot_pct", overshoot, thesis.overshoot_pct);
  for (int b = 0; b < 6; ++b) {
    if (b == axis) continue;
    double published = kNaN;
    for (const auto& [a, v] : thesis.disturbance)
      if (a == b) published = v;
    lab.metric(fmt::format("disturbance_{}_{}", kAxisNames[b], unit(b)), in_unit(b, disturbance[b]), published);
  }
  lab.keep_run("steps");
  lab.plot("steps_axes", "axes", {"steps"}, "four steps, up and down (§6.3)");
  lab.note("averages over four steps (two up, two down, §6.3), 1.5 s each, on the measured pose; settling time is "
           "NaN when a step had not stayed within 2 % by the last tenth of its 1.5 s; disturbance_* is the largest "
           "departure of another axis from its value at the step.");
}

}  // namespace

void step_x(Lab& lab) {
  StepThesis t = lab.is("prototype64-laser") ? StepThesis{0.049, 0.092, 1.41, {{5, 0.05}}}
                 : lab.is("prototype64-camera") ? StepThesis{0.045, 0.088, 0.275, {{5, 0.01}}}
                                                 : StepThesis{0.045, 0.578, 14.0};
  step_test(lab, 0, 0.008, t);
}

void step_z(Lab& lab) {
  StepThesis t = lab.is("prototype64-laser") ? StepThesis{0.048, 0.572, 14.5}
                 : lab.is("prototype64-camera") ? StepThesis{0.048, 0.769, 13.2}
                                                 : StepThesis{0.051, kNaN, 18.4};
  step_test(lab, 2, 0.001, t);
}

void step_yaw(Lab& lab) {
  StepThesis t = lab.is("prototype64-laser")
                     ? StepThesis{0.042, 0.128, 3.33, {{0, 0.03}, {1, 0.03}, {2, 0.03}, {3, 0.015}, {4, 0.03}}}
                 : lab.is("prototype64-camera") ? StepThesis{0.037, 0.120, 4.06}
                                                 : StepThesis{0.032, 0.691, 14.9, {{2, 0.1}}};
  step_test(lab, 5, 1.0 * kDeg, t);
}

}  // namespace mf::experiment
