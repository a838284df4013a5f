#include "common/experiment/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace mf::experiment {

Signal measured(int a) {
  return [a](const mf::harness::Sample& s) { return s.measured[a]; };
}
Signal truth(int a) {
  return [a](const mf::harness::Sample& s) { return s.truth[a]; };
}
Signal reference(int a) {
  return [a](const mf::harness::Sample& s) { return s.reference[a]; };
}
Signal reference_used(int a) {
  return [a](const mf::harness::Sample& s) { return s.reference_used[a]; };
}

StepResponse step_response(const Samples& s, size_t first, size_t last, const Signal& y, double y0, double y1) {
  StepResponse r;
  last = std::min(last, s.size());
  if (first >= last || y1 == y0) return r;
  const double step = y1 - y0;
  const double t0 = s[first].time_s;
  double t10 = kNaN, t90 = kNaN, peak = 0;
  size_t last_outside = first;
  bool ever_outside = false;
  for (size_t i = first; i < last; ++i) {
    const double p = (y(s[i]) - y0) / step;  // progress, 1 at the target
    if (std::isnan(t10) && p >= 0.1) t10 = s[i].time_s;
    if (std::isnan(t90) && p >= 0.9) t90 = s[i].time_s;
    peak = std::max(peak, p);
    if (std::abs(p - 1) > 0.02) {
      last_outside = i;
      ever_outside = true;
    }
  }
  r.rise_time_s = t90 - t10;
  r.overshoot_pct = std::max(0.0, peak - 1) * 100;
  // Settled only if the last 10 % of the window is all inside the band.
  const size_t tail = first + (last - first) * 9 / 10;
  if (!ever_outside) r.settling_time_s = 0;
  else if (last_outside < tail) r.settling_time_s = s[last_outside + 1].time_s - t0;
  return r;
}

double latency_theory_s(double kp, double mass_kg) {
  // eq. 6.2 with d = step / 80 and F = kp * step: t = sqrt(2 (step/80) m / (kp step)) = sqrt(m / (40 kp)).
  return std::sqrt(mass_kg / (40 * kp));
}

double latency_s(const Samples& s, size_t first, size_t last, const Signal& y, double y0, double step, double kp,
                 double mass_kg) {
  last = std::min(last, s.size());
  const double d = step / 80;
  for (size_t i = first + 1; i < last; ++i) {
    const double p1 = (y(s[i]) - y0) / d;
    if (p1 < 1) continue;
    // Past it and staying past it for 5 ms: a noise spike over the threshold is not the move.
    bool stays = true;
    for (size_t j = i; j < std::min(last, i + 5); ++j) stays = stays && (y(s[j]) - y0) / d >= 1;
    if (!stays) continue;
    // Between samples the crossing is interpolated: the 1 kHz record alone would round latency to whole ms.
    const double p0 = (y(s[i - 1]) - y0) / d;
    const double t = s[i - 1].time_s + (p1 > p0 ? (1 - p0) / (p1 - p0) : 1.0) * (s[i].time_s - s[i - 1].time_s);
    return t - s[first].time_s - latency_theory_s(kp, mass_kg);
  }
  return kNaN;
}

double mean_abs(const Samples& s, size_t first, size_t last, const Signal& a, const Signal& b, int lag,
                const std::function<bool(size_t)>& keep) {
  double sum = 0;
  size_t n = 0;
  last = std::min(last, s.size());
  for (size_t i = std::max(first, static_cast<size_t>(std::max(lag, 0))); i < last; ++i) {
    if (keep && !keep(i)) continue;
    sum += std::abs(a(s[i]) - b(s[i - static_cast<size_t>(lag)]));
    ++n;
  }
  return n ? sum / static_cast<double>(n) : kNaN;
}

double mean_abs_xy(const Samples& s, size_t first, size_t last, int lag, const std::function<bool(size_t)>& keep) {
  double sum = 0;
  size_t n = 0;
  last = std::min(last, s.size());
  for (size_t i = std::max(first, static_cast<size_t>(std::max(lag, 0))); i < last; ++i) {
    if (keep && !keep(i)) continue;
    const auto& r = s[i - static_cast<size_t>(lag)].reference;
    sum += std::hypot(s[i].measured[0] - r[0], s[i].measured[1] - r[1]);
    ++n;
  }
  return n ? sum / static_cast<double>(n) : kNaN;
}

Band band(const Samples& s, size_t first, size_t last, const Signal& y) {
  Band b;
  last = std::min(last, s.size());
  for (size_t i = first; i < last; ++i) {
    const double v = y(s[i]);
    if (std::isnan(b.min) || v < b.min) b.min = v;
    if (std::isnan(b.max) || v > b.max) b.max = v;
  }
  return b;
}

double max_deviation(const Samples& s, size_t from, size_t last, const Signal& y) {
  last = std::min(last, s.size());
  if (from >= last) return kNaN;
  const double y0 = y(s[from]);
  double worst = 0;
  for (size_t i = from; i < last; ++i) worst = std::max(worst, std::abs(y(s[i]) - y0));
  return worst;
}

double standard_deviation(const Samples& s, size_t first, size_t last, const Signal& a, const Signal& b) {
  last = std::min(last, s.size());
  if (last <= first + 1) return kNaN;
  double sum = 0, sum2 = 0;
  for (size_t i = first; i < last; ++i) {
    const double e = a(s[i]) - b(s[i]);
    sum += e;
    sum2 += e * e;
  }
  const double n = static_cast<double>(last - first);
  return std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1)));
}

std::function<bool(size_t)> at_constant_speed(const Samples& s, double speed, bool rotation) {
  return [&s, speed, rotation](size_t i) {
    const auto& v = s[i].reference_velocity;
    const double m = rotation ? std::abs(v[5]) : std::hypot(v[0], v[1]);
    return m > 1e-6 && std::abs(m - speed) <= 0.01 * speed;
  };
}

double ramp_end_overshoot(const Samples& s, size_t first, size_t last) {
  last = std::min(last, s.size());
  double worst = 0;
  for (size_t i = std::max<size_t>(first, 1); i < last; ++i) {
    const auto& v = s[i - 1].reference_velocity;
    const double speed = std::hypot(v[0], v[1]);
    if (speed < 1e-4 || std::hypot(s[i].reference_velocity[0], s[i].reference_velocity[1]) > 1e-9) continue;
    const double dx = v[0] / speed, dy = v[1] / speed;
    for (size_t j = i; j < std::min(last, i + 500); ++j) {
      const double along = (s[j].measured[0] - s[i].reference[0]) * dx + (s[j].measured[1] - s[i].reference[1]) * dy;
      worst = std::max(worst, along);
    }
  }
  return worst;
}

Signal measured_gap() {
  return [](const mf::harness::Sample& s) { return s.measured[2] - (s.reference_used[2] - s.reference[2]); };
}

Signal error(int a) {
  return [a](const mf::harness::Sample& s) { return s.measured[a] - s.reference_used[a]; };
}

}  // namespace mf::experiment
