// §6.4's trajectories and motion range, and §7.2's state-estimator comparisons.
#include <cmath>
#include <limits>
#include <tuple>

#include <fmt/format.h>

#include "common/experiment/lab.hpp"
#include "common/experiment/registry.hpp"
#include "common/stator/coil_map.hpp"

namespace mf::experiment {

namespace {

using mf::planner::ShapeRequest;

double mm(double m) { return m * 1e3; }
double deg(double rad) { return rad / kDeg; }

// The x-y reference moves along one axis at `speed` (within 1 %), the other at rest.
std::function<bool(size_t)> along(const Samples& s, int axis, double speed) {
  return [&s, axis, speed](size_t i) {
    const auto& v = s[i].reference_velocity;
    return std::abs(std::abs(v[axis]) - speed) <= 0.01 * speed && std::abs(v[1 - axis]) < 1e-6;
  };
}

// The largest |error| in the axes that should hold still during an x-y motion: z (gap), alpha, beta, gamma.
void fluctuations(Lab& lab, const Samples& s, size_t first, size_t last, const std::string& suffix, double thesis_z_mm,
                  double thesis_ab_deg, double thesis_gamma_deg) {
  double z = 0, a = 0, b = 0, g = 0;
  for (size_t i = first; i < std::min(last, s.size()); ++i) {
    z = std::max(z, std::abs(s[i].measured[2] - s[i].reference_used[2]));
    a = std::max(a, std::abs(s[i].measured[3] - s[i].reference[3]));
    b = std::max(b, std::abs(s[i].measured[4] - s[i].reference[4]));
    g = std::max(g, std::abs(s[i].measured[5] - s[i].reference[5]));
  }
  lab.metric("max_error_z_mm" + suffix, mm(z), thesis_z_mm);
  lab.metric("max_error_alpha_deg" + suffix, deg(a), thesis_ab_deg);
  lab.metric("max_error_beta_deg" + suffix, deg(b), thesis_ab_deg);
  lab.metric("max_error_gamma_deg" + suffix, deg(g), thesis_gamma_deg);
}

// The levitation gap's band during a motion (the thesis's "z from 5.6 mm to 7.2 mm").
void gap_band(Lab& lab, const Samples& s, size_t first, size_t last, const std::string& suffix, double thesis_min_mm,
              double thesis_max_mm) {
  const Band b = band(s, first, last, measured_gap());
  lab.metric("z_min_mm" + suffix, mm(b.min), thesis_min_mm);
  lab.metric("z_max_mm" + suffix, mm(b.max), thesis_max_mm);
}

struct Motion {
  bool completed = false;
  std::string failure;
  size_t first = 0, last = 0;
  mf::harness::ContactRecord contacts;  // from lift-off, the way to the start included
};

// Levitates (with or without the estimator), moves to the start, then runs `body`; records where it ran.
template <class Body>
Motion run_motion(Lab& lab, bool estimator, double x0, double y0, Body body) {
  auto& loop = lab.levitate(estimator);
  Motion m;
  lab.goal_xy(x0, y0);
  if (!lab.run_until_idle(30, 0.5)) {
    m.failure = "on the way to the start: " + lab.failure();
    m.contacts = loop.contacts();
    lab.keep_run("failed-" + std::to_string(lab.loop().samples().size()));
    return m;
  }
  m.first = loop.samples().size();
  m.completed = body();
  m.last = loop.samples().size();
  m.contacts = loop.contacts();
  if (!m.completed) {
    m.failure = lab.failure();
    lab.keep_run("failed-" + std::to_string(m.last));
  }
  return m;
}

// x ramps over the installation's travel, `ramps` of them (two each way, §6.4), at `speed` and 2.5 m/s^2.
Motion x_ramps(Lab& lab, double speed, bool estimator, int ramps = 4) {
  lab.set("planner.max_speed_m_per_s", speed);
  lab.set("planner.acceleration_m_per_s2", 2.5);
  const double travel = lab.installation().stator().travel_limit_x_m();
  return run_motion(lab, estimator, -travel, lab.installation().movers(0).start_y_m(), [&] {
    for (int k = 0; k < ramps; ++k) {
      lab.goal(0, k % 2 ? -travel : travel);
      if (!lab.run_until_idle(30, 0.5)) return false;
    }
    return true;
  });
}

Motion shape(Lab& lab, bool estimator, double x0, double y0, const ShapeRequest& q) {
  if (q.speed_m_per_s > lab.installation().planner().max_speed_m_per_s()) lab.set("planner.max_speed_m_per_s", q.speed_m_per_s);
  return run_motion(lab, estimator, x0, y0, [&] {
    lab.shape(q);
    return lab.run_until_idle(600, 0.5);
  });
}

// The full rectangle of §6.4 (Fig. 6.17): the travel limits, corner to corner.
Motion full_rectangle(Lab& lab, double speed, bool estimator) {
  const auto& st = lab.installation().stator();
  ShapeRequest q;
  q.kind = ShapeRequest::kRectangle;
  q.width_m = 2 * st.travel_limit_x_m();
  q.height_m = 2 * st.travel_limit_y_m();
  q.speed_m_per_s = speed;
  q.acceleration_m_per_s2 = 2.5;
  return shape(lab, estimator, -st.travel_limit_x_m(), -st.travel_limit_y_m(), q);
}

// Where the yaw runs spin (§6.4). Over a coil's centre, the thesis says, 45 deg of yaw puts many coil centres under
// the array's gaps and the lift runs out; a full turn "is only possible at certain locations", where "the mover
// center is between two coils" (Fig. 6.15): here the midpoint of the coil nearest the installation's start (the
// lowest first on a tie) and its neighbour in x. Between four coils, where the floors start, is no better than
// over one. The lasers' +-20 deg (Fig. 6.13) turn at the start: the thesis's (-38, -38) mm is its laser frame's
// centre, and ours is centred on the origin, +-36 mm of travel about it.
struct SpinSite {
  double x_m, y_m;
};

SpinSite start_site(const Lab& lab) {
  const auto& mover = lab.installation().movers(0);
  return {mover.start_x_m(), mover.start_y_m()};
}

SpinSite above_a_coil(const Lab& lab, const mf::stator::CoilMap& map) {
  const auto& mover = lab.installation().movers(0);
  const Eigen::Vector2d start(mover.start_x_m(), mover.start_y_m());
  auto rank = [&](const Eigen::Vector3d& c) {
    return std::make_tuple(std::round((c.head<2>() - start).norm() * 1e4), c.x(), c.y());
  };
  const Eigen::Vector3d* best = nullptr;
  for (const auto& coil : map.coils())
    if (!best || rank(coil.center_in_global_m) < rank(*best)) best = &coil.center_in_global_m;
  return {best->x(), best->y()};
}

SpinSite between_two_coils(const Lab& lab) {
  const auto map = mf::stator::CoilMap::from_config(lab.installation().stator());
  const SpinSite c = above_a_coil(lab, map);
  double next_x = std::numeric_limits<double>::infinity();
  for (const auto& coil : map.coils()) {
    const auto& p = coil.center_in_global_m;
    if (p.x() > c.x_m + 1e-3 && std::abs(p.y() - c.y_m) < 5e-3) next_x = std::min(next_x, p.x());
  }
  if (!std::isfinite(next_x)) throw std::runtime_error("no coil beside the one at the start: no site for a full turn");
  return {0.5 * (c.x_m + next_x), c.y_m};
}

// At `site`, spins yaw from `from` to `to` (rad) at `speed` and `acceleration`, `ramps` times back and forth.
Motion yaw_ramps(Lab& lab, SpinSite site, double from, double to, double speed, double acceleration, bool estimator,
                 int ramps) {
  lab.set("planner.max_speed_rad_per_s", speed);
  lab.set("planner.acceleration_rad_per_s2", acceleration);
  auto& loop = lab.levitate(estimator);
  Motion m;
  lab.goal_xy(site.x_m, site.y_m);
  if (!lab.run_until_idle(30, 0.5)) {
    m.failure = "on the way to the site: " + lab.failure();
    m.contacts = loop.contacts();
    return m;
  }
  lab.goal(5, from);
  if (!lab.run_until_idle(60, 0.5)) {
    m.failure = "on the way to the start: " + lab.failure();
    m.contacts = loop.contacts();
    return m;
  }
  m.first = loop.samples().size();
  m.completed = true;
  for (int k = 0; k < ramps && m.completed; ++k) {
    lab.goal(5, k % 2 ? from : to);
    m.completed = lab.run_until_idle(60, 0.5);
  }
  m.last = loop.samples().size();
  m.contacts = loop.contacts();
  if (!m.completed) m.failure = lab.failure();
  return m;
}

void note_touches(Lab& lab, const std::string& run, const Motion& m) {
  if (m.contacts.touches == 0) return;
  lab.note(fmt::format("{}: touched the stator {} times, {:.0f} ms in all, the longest {:.0f} ms", run,
                       m.contacts.touches, m.contacts.total_s * 1e3, m.contacts.longest_s * 1e3));
}

// Whether the run finished (the thesis's criterion: no shut-off, no tripped supply; Lab::failed), and how it
// touched the cover sheet on the way, which the thesis could not see: the scrapes counted, and the lowest point.
void completed(Lab& lab, const Motion& m, const std::string& suffix = "") {
  const std::string which = suffix.empty() ? "" : " (" + suffix.substr(1) + ")";
  lab.metric("completed" + suffix, m.completed ? 1 : 0, 1);
  lab.metric("touches" + suffix, m.contacts.touches);
  lab.metric("contact_ms" + suffix, m.contacts.total_s * 1e3);
  if (std::isfinite(m.contacts.min_clearance_m)) lab.metric("min_clearance_mm" + suffix, mm(m.contacts.min_clearance_m));
  if (!m.completed) lab.note("did not complete" + which + ": " + m.failure);
  note_touches(lab, suffix.empty() ? "the run" : "the run" + which, m);
}

std::string speed_suffix(double speed) { return fmt::format("_{:.0f}mm_s", speed * 1e3); }

}  // namespace

void square(Lab& lab) {
  const bool laser = lab.is("prototype64-laser");
  const double side = laser ? 0.068 : 0.240;  // Fig. 6.12: 68 mm with the lasers; Fig. 6.14: the full 240 mm
  ShapeRequest q;
  q.kind = ShapeRequest::kRectangle;
  q.width_m = q.height_m = side;
  q.speed_m_per_s = 0.3;
  q.acceleration_m_per_s2 = 2.5;
  const Motion m = shape(lab, false, -side / 2, -side / 2, q);
  const auto& s = lab.loop().samples();
  completed(lab, m);
  lab.metric("overshoot_mm", mm(ramp_end_overshoot(s, m.first, m.last)), laser ? 1.6 : kNaN);
  lab.metric("mae_xy_mm", mm(mean_abs_xy(s, m.first, m.last, 0, at_constant_speed(s, 0.3))));
  fluctuations(lab, s, m.first, m.last, "", laser ? kNaN : 0.5, laser ? 0.17 : 0.2, laser ? kNaN : 0.06);
  lab.keep_run("square");
  lab.plot("square_xy", "xy", {"square"}, fmt::format("{:.0f} mm square at 300 mm/s", mm(side)));
  lab.plot("square_axes", "axes", {"square"}, fmt::format("{:.0f} mm square at 300 mm/s", mm(side)));
  lab.note(fmt::format("{0:.0f} x {0:.0f} mm square at 300 mm/s, 2500 mm/s^2 (§6.4); max_error_* is the largest "
                       "departure from the reference in the axes that should hold still, overshoot the largest run past "
                       "a corner.", mm(side)));
}

void xramp(Lab& lab) {
  const Motion m = x_ramps(lab, 0.5, false);
  const auto& s = lab.loop().samples();
  completed(lab, m);
  lab.metric("mae_x_mm", mm(mean_abs(s, m.first, m.last, measured(0), reference(0), 0, along(s, 0, 0.5))), 2.803);
  lab.metric("overshoot_mm", mm(ramp_end_overshoot(s, m.first, m.last)), 2.0);
  gap_band(lab, s, m.first, m.last, "", 5.6, 7.2);
  lab.metric("max_error_beta_deg", deg(band(s, m.first, m.last, error(4)).max), 0.2);
  lab.keep_run("xramp");
  lab.plot("xramp_axes", "axes", {"xramp"}, "x ramps at 500 mm/s");
  lab.note("four ramps over +-120 mm at 500 mm/s and 2500 mm/s^2 (§6.4, Fig. 6.16); mae_x over the constant-speed "
           "parts; z is the levitation gap.");
}

void rectangle(Lab& lab) {
  const Motion m = full_rectangle(lab, 0.5, false);
  const auto& s = lab.loop().samples();
  completed(lab, m);
  lab.metric("mae_x_mm", mm(mean_abs(s, m.first, m.last, measured(0), reference(0), 0, along(s, 0, 0.5))), 0.326);
  lab.metric("mae_y_mm", mm(mean_abs(s, m.first, m.last, measured(1), reference(1), 0, along(s, 1, 0.5))), 0.297);
  lab.metric("overshoot_mm", mm(ramp_end_overshoot(s, m.first, m.last)), 3.5);
  const Band z = band(s, m.first, m.last, measured_gap());
  lab.metric("z_range_mm", mm(z.max - z.min), 1.5);
  fluctuations(lab, s, m.first, m.last, "", kNaN, 0.45, 0.22);
  lab.keep_run("rectangle");
  lab.plot("rectangle_xy", "xy", {"rectangle"}, "2060 x 1454 mm rectangle at 500 mm/s");
  lab.plot("rectangle_axes", "axes", {"rectangle"}, "2060 x 1454 mm rectangle at 500 mm/s");
  lab.note("the travel limits corner to corner (+-1030 x +-727 mm) at 500 mm/s, 2500 mm/s^2 (§6.4, Fig. 6.17).");
}

void yaw_spin(Lab& lab) {
  Motion m;
  if (lab.is("prototype64-laser")) {  // Fig. 6.13: -20 to 20 deg at 75 deg/s, 200 deg/s^2
    m = yaw_ramps(lab, start_site(lab), -20 * kDeg, 20 * kDeg, 75 * kDeg, 200 * kDeg, false, 2);
  } else {  // Fig. 6.15 and 6.18: a full turn at 75 deg/s, 75 (prototype) or 100 (MagFloor) deg/s^2
    m = yaw_ramps(lab, between_two_coils(lab), 0, 360 * kDeg, 75 * kDeg, (lab.is("magfloor-camera") ? 100 : 75) * kDeg,
                  false, 2);
  }
  const auto& s = lab.loop().samples();
  completed(lab, m);
  const bool laser = lab.is("prototype64-laser"), floor = lab.is("magfloor-camera");
  lab.metric("max_error_x_mm", mm(std::max(-band(s, m.first, m.last, error(0)).min, band(s, m.first, m.last, error(0)).max)),
             laser ? 0.35 : floor ? 0.5 : kNaN);
  lab.metric("max_error_y_mm", mm(std::max(-band(s, m.first, m.last, error(1)).min, band(s, m.first, m.last, error(1)).max)),
             laser ? 0.35 : floor ? 0.5 : kNaN);
  double z = 0, a = 0, b = 0;
  for (size_t i = m.first; i < m.last; ++i) {
    z = std::max(z, std::abs(s[i].measured[2] - s[i].reference_used[2]));
    a = std::max(a, std::abs(s[i].measured[3]));
    b = std::max(b, std::abs(s[i].measured[4]));
  }
  lab.metric("max_error_z_mm", mm(z), laser ? 0.22 : floor ? 0.5 : 0.2);
  lab.metric("max_error_alpha_deg", deg(a), laser ? 0.09 : floor ? 0.3 : 0.1);
  lab.metric("max_error_beta_deg", deg(b), laser ? 0.09 : floor ? 0.3 : 0.1);
  lab.metric("mae_gamma_deg", deg(mean_abs(s, m.first, m.last, measured(5), reference(5), 0, at_constant_speed(s, 75 * kDeg, true))));
  lab.keep_run("yaw-spin");
  lab.plot("yaw_spin_axes", "axes", {"yaw-spin"}, "yaw ramps at 75 deg/s");
  const SpinSite site = laser ? start_site(lab) : between_two_coils(lab);
  lab.note(fmt::format("yaw there and back at 75 deg/s at ({:.1f}, {:.1f}) mm, {} (§6.4, Fig. 6.13/6.15).",
                       mm(site.x_m), mm(site.y_m), laser ? "the start, +-20 deg" : "between two coils, a full turn"));
}

namespace {

// Three loops of a shape per speed at 2500 mm/s^2, from its start at (-r_x, 0); the mean x-y error over the middle
// loop (the second third of the shape's time) per speed. Returns the runs' labels.
std::vector<std::string> loops_at_speeds(Lab& lab, ShapeRequest::Kind kind, double rx, double ry,
                                         const std::vector<double>& speeds, const std::vector<double>& thesis,
                                         const std::string& label) {
  std::vector<std::string> runs;
  for (size_t k = 0; k < speeds.size(); ++k) {
    lab.progress(fmt::format("{} at {:.0f} mm/s", label, speeds[k] * 1e3));
    ShapeRequest q;
    q.kind = kind;
    q.radius_x_m = rx;
    q.radius_y_m = ry;
    q.speed_m_per_s = speeds[k];
    q.acceleration_m_per_s2 = 2.5;
    q.loops = 3;
    const Motion m = shape(lab, false, -rx, 0, q);
    const auto& s = lab.loop().samples();
    completed(lab, m, speed_suffix(speeds[k]));
    const size_t n = m.last - m.first;
    lab.metric("mae_xy_mm" + speed_suffix(speeds[k]), mm(mean_abs_xy(s, m.first + n / 3, m.first + 2 * n / 3)), thesis[k]);
    runs.push_back(fmt::format("{}-{:.0f}mm_s", label, speeds[k] * 1e3));
    lab.keep_run(runs.back());
  }
  return runs;
}

}  // namespace

void circle(Lab& lab) {
  const bool floor = lab.is("magfloor-camera");
  const double radius = floor ? 0.497 : 0.120;  // 994 mm and 240 mm diameters
  const auto runs = loops_at_speeds(lab, ShapeRequest::kCircle, radius, radius,
                                    floor ? std::vector<double>{0.1, 0.3, 0.5} : std::vector<double>{0.1, 0.2, 0.3},
                                    floor ? std::vector<double>{0.166, 0.311, 0.767} : std::vector<double>{0.359, 0.878, 1.286},
                                    "circle");
  lab.plot("circle_xy", "xy", runs, fmt::format("{:.0f} mm circles", mm(2 * radius)));
  lab.note("three loops per speed at 2500 mm/s^2; the metric is the mean x-y distance over the middle loop "
           "(§6.4, Fig. 6.19-6.20).");
}

void figure_eight(Lab& lab) {
  const auto runs = loops_at_speeds(lab, ShapeRequest::kFigureEight, 0.497, 0.2, {0.1, 0.3, 0.5}, {0.124, 0.191, 0.387},
                                    "eight");
  lab.plot("figure_eight_xy", "xy", runs, "figure-eights");
  lab.note("the thesis gives no size for Fig. 6.21: r_x = 497 mm (the circle's) and r_y = 200 mm (r_x > 2 r_y, "
           "Appendix A.2); three loops, the middle one measured.");
}

void max_speed(Lab& lab) {
  const std::vector<double> speeds{0.5, 0.7, 1.0, 1.2, 1.5};
  const std::vector<double> spins{75, 150, 250, 360, 450};  // deg/s
  for (const bool est : {false, true}) {
    const std::string suffix = est ? "_with_estimator" : "_without_estimator";
    double best = 0, best_untouched = 0;
    bool touched = false;  // at this speed or a lower one
    for (const double v : speeds) {
      lab.progress(fmt::format("max-speed: x ramps at {:.0f} mm/s{}", v * 1e3, est ? " with the estimator" : ""));
      const Motion m = x_ramps(lab, v, est, 2);
      if (!m.completed) {
        lab.note(fmt::format("x ramps at {:.0f} mm/s{}: {}", v * 1e3, est ? " with the estimator" : "", m.failure));
        break;
      }
      best = v;
      touched = touched || m.contacts.touches > 0;
      if (!touched) best_untouched = v;
      note_touches(lab, fmt::format("x ramps at {:.0f} mm/s{}", v * 1e3, est ? " with the estimator" : ""), m);
      if (v == 1.0 && est) {
        lab.keep_run("xramp-1000mm_s-estimator");
        lab.plot("max_speed_xramp_axes", "axes", {"xramp-1000mm_s-estimator"}, "x ramps at 1000 mm/s with the estimator");
      }
    }
    lab.metric("max_speed_mm_s" + suffix, best * 1e3, est ? 1000 : 500);
    lab.metric("max_speed_mm_s_untouched" + suffix, best_untouched * 1e3);
    double best_spin = 0, best_spin_untouched = 0;
    bool spin_touched = false;
    for (const double w : spins) {
      lab.progress(fmt::format("max-speed: yaw at {:.0f} deg/s{}", w, est ? " with the estimator" : ""));
      const Motion m = yaw_ramps(lab, between_two_coils(lab), 0, 720 * kDeg, w * kDeg, 500 * kDeg, est, 2);
      if (!m.completed) {
        lab.note(fmt::format("yaw at {:.0f} deg/s{}: {}", w, est ? " with the estimator" : "", m.failure));
        break;
      }
      best_spin = w;
      spin_touched = spin_touched || m.contacts.touches > 0;
      if (!spin_touched) best_spin_untouched = w;
      note_touches(lab, fmt::format("yaw at {:.0f} deg/s{}", w, est ? " with the estimator" : ""), m);
    }
    lab.metric("max_yaw_speed_deg_s" + suffix, best_spin, est ? 360 : 75);
    lab.metric("max_yaw_speed_deg_s_untouched" + suffix, best_spin_untouched);
  }
  lab.note("x ramps over +-1030 mm (there and back) at 2500 mm/s^2, and yaw two turns each way at 500 deg/s^2 (§7.2), "
           "at rising speeds until one fails (the thesis's criterion: a shut-off or a tripped supply; here also a landing, "
           "50 ms in contact); *_untouched is the highest speed before the first that touched the stator at all.");
}

void estimator(Lab& lab) {
  if (lab.is("prototype64-camera")) {  // Fig. 7.2: the 500 mm/s x ramp with and without
    for (const bool est : {false, true}) {
      const std::string suffix = est ? "_with_estimator" : "_without_estimator";
      lab.progress("estimator: x ramps" + suffix);
      const Motion m = x_ramps(lab, 0.5, est);
      const auto& s = lab.loop().samples();
      completed(lab, m, suffix);
      // §7.2: with the estimator the measurement is compared with the reference of 7 ms before.
      lab.metric("mae_x_mm" + suffix, mm(mean_abs(s, m.first, m.last, measured(0), reference(0), est ? 7 : 0, along(s, 0, 0.5))),
                 est ? 4.851 : 2.803);
      gap_band(lab, s, m.first, m.last, suffix, est ? 6.2 : 5.6, est ? 7.0 : 7.2);
      lab.keep_run("xramp" + suffix);
    }
    lab.plot("estimator_xramp_axes", "axes", {"xramp_without_estimator", "xramp_with_estimator"},
             "x ramps at 500 mm/s without and with the state estimator");
  } else {  // Fig. 7.4-7.5: the rectangle at 500 mm/s with and without, and at 1000 mm/s with
    struct Case {
      double speed;
      bool est;
      double mae_x, mae_y, z_min, z_max, beta;
    };
    const Case cases[] = {{0.5, false, 0.326, 0.297, 4.85, 7.88, 0.46},
                          {0.5, true, 0.324, 0.361, 5.95, 7.30, 0.3},
                          {1.0, true, 0.985, 1.214, kNaN, kNaN, 0.33}};
    std::vector<std::string> runs;
    for (const auto& c : cases) {
      const std::string suffix = speed_suffix(c.speed) + (c.est ? "_with_estimator" : "_without_estimator");
      lab.progress("estimator: rectangle" + suffix);
      const Motion m = full_rectangle(lab, c.speed, c.est);
      const auto& s = lab.loop().samples();
      completed(lab, m, suffix);
      const int lag = c.est ? 7 : 0;
      lab.metric("mae_x_mm" + suffix, mm(mean_abs(s, m.first, m.last, measured(0), reference(0), lag, along(s, 0, c.speed))), c.mae_x);
      lab.metric("mae_y_mm" + suffix, mm(mean_abs(s, m.first, m.last, measured(1), reference(1), lag, along(s, 1, c.speed))), c.mae_y);
      gap_band(lab, s, m.first, m.last, suffix, c.z_min, c.z_max);
      lab.metric("max_error_beta_deg" + suffix, deg(std::max(-band(s, m.first, m.last, error(4)).min, band(s, m.first, m.last, error(4)).max)), c.beta);
      runs.push_back("rectangle" + suffix);
      lab.keep_run(runs.back());
    }
    lab.plot("estimator_rectangle_axes", "axes", {runs[0], runs[1]}, "rectangle at 500 mm/s without and with the estimator");
    lab.plot("estimator_rectangle_1000_axes", "axes", {runs[2]}, "rectangle at 1000 mm/s with the estimator");
  }
  lab.note("with the estimator the error is taken against the reference of 7 ms before, as §7.2 does; z is the gap.");
}

}  // namespace mf::experiment
