#include "common/magnetics/harmonic_fit.hpp"

#include <cmath>
#include <functional>

#include <Eigen/Dense>

#include "common/magnetics/harmonic_yaw_fit.hpp"

namespace mf::magnetics {
namespace {

// One data point of an edge-series fit: value = sum over terms of amplitude * phi_m(u) (m = 0..6).
struct Term {
  double amplitude;
  double u;
};
struct SeriesPoint {
  double value;
  Term terms[2];
  int term_count;
};

double basis(int m, double phase) {
  if (m == 0) return 1.0;
  const int n = (m + 1) / 2;
  return (m % 2 == 1) ? std::cos(n * phase) : std::sin(n * phase);
}

// Linear least squares for the 7 coefficients at a fixed w; returns the residual sum of squares.
double solve_series(const std::vector<SeriesPoint>& pts, double w, double u0, Eigen::Matrix<double, 7, 1>& c) {
  Eigen::Matrix<double, 7, 7> ata = Eigen::Matrix<double, 7, 7>::Zero();
  Eigen::Matrix<double, 7, 1> atb = Eigen::Matrix<double, 7, 1>::Zero();
  for (const auto& p : pts) {
    Eigen::Matrix<double, 7, 1> row = Eigen::Matrix<double, 7, 1>::Zero();
    for (int t = 0; t < p.term_count; ++t)
      for (int m = 0; m < 7; ++m) row[m] += p.terms[t].amplitude * basis(m, w * (p.terms[t].u - u0));
    ata += row * row.transpose();
    atb += row * p.value;
  }
  c = ata.ldlt().solve(atb);
  double rss = 0;
  for (const auto& p : pts) {
    double f = 0;
    for (int t = 0; t < p.term_count; ++t)
      for (int m = 0; m < 7; ++m) f += c[m] * p.terms[t].amplitude * basis(m, w * (p.terms[t].u - u0));
    rss += (p.value - f) * (p.value - f);
  }
  return rss;
}

// Best w for one cz slice: a coarse scan, then golden-section refinement.
double best_frequency(const std::vector<SeriesPoint>& pts, double u0, double tau) {
  Eigen::Matrix<double, 7, 1> c;
  const double base = M_PI / tau;
  double best_w = base, best = 1e300;
  for (int k = 0; k <= 60; ++k) {
    const double w = base * (0.4 + 1.6 * k / 60.0);
    const double r = solve_series(pts, w, u0, c);
    if (r < best) { best = r; best_w = w; }
  }
  double lo = best_w - base * 1.6 / 60, hi = best_w + base * 1.6 / 60;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 40; ++it) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (solve_series(pts, a, u0, c) < solve_series(pts, b, u0, c)) hi = b;
    else lo = a;
  }
  return (lo + hi) / 2;
}

// Fits an edge series slice by slice (w then coefficients), then each quantity as a quadratic in cz.
EdgeSeries fit_series(const std::vector<std::vector<SeriesPoint>>& slices, const std::vector<double>& cz, double u0,
                      double tau) {
  std::vector<double> ws;
  for (const auto& s : slices) ws.push_back(best_frequency(s, u0, tau));
  EdgeSeries out;
  out.w = fit_quadratic(cz, ws);
  std::vector<std::vector<double>> coeff(7);
  for (size_t i = 0; i < slices.size(); ++i) {
    Eigen::Matrix<double, 7, 1> c;
    solve_series(slices[i], out.w(cz[i]), u0, c);
    for (int m = 0; m < 7; ++m) coeff[m].push_back(c[m]);
  }
  for (int m = 0; m < 7; ++m) out.c[m] = fit_quadratic(cz, coeff[m]);
  return out;
}

struct Sample {
  double cx, cy, cz;
  Wrench w;
};

}  // namespace

Quadratic fit_quadratic(const std::vector<double>& cz, const std::vector<double>& v) {
  Eigen::MatrixXd a(cz.size(), 3);
  Eigen::VectorXd b(cz.size());
  for (size_t i = 0; i < cz.size(); ++i) {
    a(static_cast<Eigen::Index>(i), 0) = 1;
    a(static_cast<Eigen::Index>(i), 1) = cz[i];
    a(static_cast<Eigen::Index>(i), 2) = cz[i] * cz[i];
    b[static_cast<Eigen::Index>(i)] = v[i];
  }
  const Eigen::Vector3d p = a.colPivHouseholderQr().solve(b);
  return {p[0], p[1], p[2]};
}

HarmonicCoefficients fit_harmonic_model(const WrenchTable& table, double com_z, const FitOptions& o) {
  HarmonicCoefficients c;
  c.pole_pitch_m = 0.0508;
  c.center_half_width_m = o.center_half_width_m;
  c.edge_end_m = o.edge_end_m;
  c.center_of_mass_z_m = com_z;
  c.fingerprint = table.fingerprint();
  const double tau = c.pole_pitch_m, u0 = o.center_half_width_m, u1 = o.edge_end_m;
  const int ncz = std::min(o.fit_cz_count, table.spec().cz_count);

  std::vector<std::vector<Sample>> slices(ncz);
  std::vector<double> czs;
  for (int iz = 0; iz < ncz; ++iz) {
    czs.push_back(table.cz_at(iz));
    for (int iy = 0; iy < table.nxy(); ++iy)
      for (int ix = 0; ix < table.nxy(); ++ix) {
        const double x = table.x_at(ix), y = table.x_at(iy);
        if (std::abs(x) > u1 || std::abs(y) > u1) continue;
        slices[iz].push_back({x, y, table.cz_at(iz), table.sample(ix, iy, iz, 0)});
      }
  }
  auto in_center = [&](const Sample& s) { return std::abs(s.cx) <= u0 && std::abs(s.cy) <= u0; };

  // eq. 2.8 amplitudes per slice, then ln K as a quadratic in cz (exponential decay).
  std::vector<double> lkx, lky, lkz;
  for (const auto& sl : slices) {
    double nx = 0, dx = 0, ny = 0, dy = 0, nz = 0, dz = 0;
    for (const auto& s : sl) {
      if (!in_center(s)) continue;
      const double ex = M_PI * s.cx / tau, ey = M_PI * s.cy / tau;
      const double gx = std::cos(ex) * std::sin(ey), gy = std::sin(ex) * std::cos(ey), gz = std::sin(ex) * std::sin(ey);
      nx += s.w[0] * gx; dx += gx * gx;
      ny += s.w[1] * gy; dy += gy * gy;
      nz += s.w[2] * gz; dz += gz * gz;
    }
    const double kx = nx / dx, ky = ny / dy, kz = nz / dz;
    c.kx_sign = kx < 0 ? -1 : 1;
    c.ky_sign = ky < 0 ? -1 : 1;
    c.kz_sign = kz < 0 ? -1 : 1;
    lkx.push_back(std::log(std::abs(kx)));
    lky.push_back(std::log(std::abs(ky)));
    lkz.push_back(std::log(std::abs(kz)));
  }
  c.kx = fit_quadratic(czs, lkx);
  c.ky = fit_quadratic(czs, lky);
  c.kz = fit_quadratic(czs, lkz);

  // Edge force series f1, f2, f3 (edges only; corners follow by superposition).
  std::vector<std::vector<SeriesPoint>> p1(ncz), p2(ncz), p3(ncz);
  for (int iz = 0; iz < ncz; ++iz) {
    const double cz = czs[iz];
    const auto [kx, ky, kz] = c.amplitudes(cz);
    for (const auto& s : slices[iz]) {
      const double ax = std::abs(s.cx), ay = std::abs(s.cy);
      const double sx = s.cx < 0 ? -1 : 1, sy = s.cy < 0 ? -1 : 1;
      const double ex = M_PI * s.cx / tau, ey = M_PI * s.cy / tau;
      if (ay > u0 && ax <= u0) {  // edge of constant y
        p1[iz].push_back({s.w[0], {{kx * std::cos(ex) * sy, ay}, {}}, 1});
        p2[iz].push_back({s.w[1], {{ky * std::sin(ex), ay}, {}}, 1});
        p3[iz].push_back({s.w[2], {{kz * std::sin(ex) * sy, ay}, {}}, 1});
      } else if (ax > u0 && ay <= u0) {  // edge of constant x, by the swap
        p1[iz].push_back({s.w[1], {{ky * std::cos(ey) * sx, ax}, {}}, 1});
        p2[iz].push_back({s.w[0], {{kx * std::sin(ey), ax}, {}}, 1});
        p3[iz].push_back({s.w[2], {{kz * std::sin(ey) * sx, ax}, {}}, 1});
      }
    }
  }
  c.f1 = fit_series(p1, czs, u0, tau);
  c.f2 = fit_series(p2, czs, u0, tau);
  c.f3 = fit_series(p3, czs, u0, tau);

  // Effective torque arms (eq. 2.9) in the centre, against the model's own forces.
  {
    HarmonicModel forces_only(c);
    Eigen::MatrixXd a1, a2, a3;
    std::vector<std::array<double, 4>> r1, r2;
    std::vector<std::array<double, 3>> r3;
    for (const auto& sl : slices)
      for (const auto& s : sl) {
        if (!in_center(s)) continue;
        const Wrench m = forces_only.wrench(s.cx, s.cy, s.cz, RelativeYaw{});
        const double zr = s.cz - com_z;
        const double sx = s.cx < 0 ? -1 : 1, sy = s.cy < 0 ? -1 : 1;
        // Tx - (cy Fz - zr Fy) = sy dy1 Fz - dz1(cz) Fy
        r1.push_back({sy * m[2], -m[1], -m[1] * s.cz, s.w[3] - (s.cy * m[2] - zr * m[1])});
        r1.back()[2] = -m[1] * s.cz;
        // Ty - (-cx Fz + zr Fx) = -sx dx1 Fz + dz2(cz) Fx
        r2.push_back({-sx * m[2], m[0], m[0] * s.cz, s.w[4] - (-s.cx * m[2] + zr * m[0])});
        // Tz - (cx Fy - cy Fx) = sx dx2 Fy - sy dy2 Fx
        r3.push_back({sx * m[1], -sy * m[0], s.w[5] - (s.cx * m[1] - s.cy * m[0])});
      }
    auto lsq = [](const auto& rows, int n) {
      Eigen::MatrixXd a(rows.size(), n);
      Eigen::VectorXd b(rows.size());
      for (size_t i = 0; i < rows.size(); ++i) {
        for (int k = 0; k < n; ++k) a(static_cast<Eigen::Index>(i), k) = rows[i][k];
        b[static_cast<Eigen::Index>(i)] = rows[i][n];
      }
      return Eigen::VectorXd(a.colPivHouseholderQr().solve(b));
    };
    const Eigen::VectorXd x1 = lsq(r1, 3), x2 = lsq(r2, 3), x3 = lsq(r3, 2);
    c.dy1 = x1[0];
    c.dz1 = {x1[1], x1[2], 0};
    c.dx1 = x2[0];
    c.dz2 = {x2[1], x2[2], 0};
    c.dx2 = x3[0];
    c.dy2 = x3[1];
  }

  // Edge and corner torque series on what the arms leave.
  {
    HarmonicModel arms_only(c);
    std::vector<std::vector<SeriesPoint>> q1(ncz), q2(ncz), q3(ncz), q4(ncz);
    for (int iz = 0; iz < ncz; ++iz) {
      for (const auto& s : slices[iz]) {
        const double ax = std::abs(s.cx), ay = std::abs(s.cy);
        const double sx = s.cx < 0 ? -1 : 1, sy = s.cy < 0 ? -1 : 1;
        const double ex = M_PI * s.cx / tau, ey = M_PI * s.cy / tau;
        const Wrench r = s.w - arms_only.wrench(s.cx, s.cy, s.cz, RelativeYaw{});
        if (ay > u0 && ax <= u0) {
          q1[iz].push_back({r[3], {{std::sin(ex), ay}, {}}, 1});
          q2[iz].push_back({r[4], {{std::cos(ex) * sy, ay}, {}}, 1});
          q3[iz].push_back({r[5], {{std::cos(ex), ay}, {}}, 1});
        } else if (ax > u0 && ay <= u0) {
          q1[iz].push_back({r[4], {{-std::sin(ey), ax}, {}}, 1});
          q2[iz].push_back({r[3], {{-std::cos(ey) * sx, ax}, {}}, 1});
          q3[iz].push_back({r[5], {{-std::cos(ey), ax}, {}}, 1});
        } else if (ax > u0 && ay > u0) {
          const double f2y = c.f2(ay, s.cz, u0, u1), f2x = c.f2(ax, s.cz, u0, u1);
          q4[iz].push_back({r[5], {{f2y, ax}, {-f2x, ay}}, 2});
        }
      }
    }
    c.t1 = fit_series(q1, czs, u0, tau);
    c.t2 = fit_series(q2, czs, u0, tau);
    c.t3 = fit_series(q3, czs, u0, tau);
    c.t4 = fit_series(q4, czs, u0, tau);
  }
  fit_relative_yaw(table, czs, u0, u1, c);
  return c;
}

std::vector<FitErrorRow> fit_errors(const HarmonicModel& model, const WrenchTable& table, int cz_count) {
  const double u0 = model.coefficients().center_half_width_m, u1 = model.coefficients().edge_end_m;
  const double deg = M_PI / 180;
  // Peaks over every yaw: the errors of every row are in the same units.
  double peak[6] = {0};
  for (int iyaw = 0; iyaw < table.spec().yaw_count; ++iyaw)
    for (int iz = 0; iz < cz_count; ++iz)
      for (int iy = 0; iy < table.nxy(); ++iy)
        for (int ix = 0; ix < table.nxy(); ++ix) {
          if (std::abs(table.x_at(ix)) > u1 || std::abs(table.x_at(iy)) > u1) continue;
          const Wrench truth = table.sample(ix, iy, iz, iyaw);
          for (int k = 0; k < 6; ++k) peak[k] = std::max(peak[k], std::abs(truth[k]));
        }
  std::vector<FitErrorRow> rows;
  auto measure = [&](const std::string& region, double yaw_lo_deg, double yaw_hi_deg,
                     const std::function<bool(double, double)>& keep) {
    double se[6] = {0};
    long n = 0;
    for (int iyaw = 0; iyaw < table.spec().yaw_count; ++iyaw) {
      // The quarter turn's mirror: a yaw of 90 - psi degrees is in psi's band.
      const double yaw = table.yaw_at(iyaw), folded_deg = std::min(yaw, M_PI / 2 - yaw) / deg;
      if (folded_deg < yaw_lo_deg - 1e-9 || folded_deg > yaw_hi_deg + 1e-9) continue;
      const RelativeYaw y = RelativeYaw::of(yaw);
      for (int iz = 0; iz < cz_count; ++iz)
        for (int iy = 0; iy < table.nxy(); ++iy)
          for (int ix = 0; ix < table.nxy(); ++ix) {
            const double x = table.x_at(ix), yy = table.x_at(iy);
            if (std::abs(x) > u1 || std::abs(yy) > u1 || !keep(std::abs(x), std::abs(yy))) continue;
            const Wrench e = table.sample(ix, iy, iz, iyaw) - model.wrench(x, yy, table.cz_at(iz), y);
            for (int k = 0; k < 6; ++k) se[k] += e[k] * e[k];
            ++n;
          }
    }
    FitErrorRow row{region, yaw_lo_deg, yaw_hi_deg, {}};
    for (int k = 0; k < 6; ++k) row.rms_pct[k] = 100.0 * std::sqrt(se[k] / static_cast<double>(std::max(n, 1L))) / peak[k];
    rows.push_back(row);
  };
  const std::pair<const char*, std::function<bool(double, double)>> regions[] = {
      {"center", [&](double ax, double ay) { return ax <= u0 && ay <= u0; }},
      {"edge", [&](double ax, double ay) { return (ax > u0) != (ay > u0); }},
      {"corner", [&](double ax, double ay) { return ax > u0 && ay > u0; }},
      {"all", [](double, double) { return true; }}};
  for (const auto& [name, keep] : regions)
    for (const auto& [lo, hi] : {std::pair{0.0, 0.0}, {7.5, 15.0}, {22.5, 30.0}, {37.5, 45.0}}) measure(name, lo, hi, keep);
  return rows;
}

}  // namespace mf::magnetics
