#include "common/magnetics/harmonic_yaw_fit.hpp"

#include <array>
#include <cmath>

#include <Eigen/Dense>

namespace mf::magnetics {
namespace {

// The relative-yaw gains (harmonic_model.hpp): per cz slice and region, the gain of each force at each yaw sample
// against the aligned ones (least squares over the region's coils, table against table), then a_1, a_2 by least
// squares over the yaw samples; each then a quadratic in cz.
enum GainIndex { kCenterXy, kCenterZ, kCornerXy, kCornerZ, kGainCount };

struct GainSums {
  double num = 0, den = 0;
  void add(double turned, double aligned) {
    num += turned * aligned;
    den += aligned * aligned;
  }
};

// The sums of the centre's and the corners' gains over one slice and yaw sample.
std::array<GainSums, kGainCount> gain_sums(const WrenchTable& table, int icz, int iyaw, double u0, double u1) {
  std::array<GainSums, kGainCount> g;
  for (int iy = 0; iy < table.nxy(); ++iy)
    for (int ix = 0; ix < table.nxy(); ++ix) {
      const double ax = std::abs(table.x_at(ix)), ay = std::abs(table.x_at(iy));
      if (ax > u1 || ay > u1) continue;
      const Wrench w0 = table.sample(ix, iy, icz, 0), w = table.sample(ix, iy, icz, iyaw);
      if (ax <= u0 && ay <= u0) {
        g[kCenterXy].add(w[0], w0[0]);
        g[kCenterXy].add(w[1], w0[1]);
        g[kCenterZ].add(w[2], w0[2]);
      } else if (ax > u0 && ay > u0) {
        g[kCornerXy].add(w[0], w0[0]);
        g[kCornerXy].add(w[1], w0[1]);
        g[kCornerZ].add(w[2], w0[2]);
      }
    }
  return g;
}

using Normal14 = Eigen::Matrix<double, 14, 14>;
using Row14 = Eigen::Matrix<double, 14, 1>;

bool on_an_edge(double ax, double ay, double u0) { return (ax > u0) != (ay > u0); }

// Calls visit(ix, iy, x_m, y_m, yaw) for the table's xy samples within u1 where keep(|x|, |y|), at every yaw sample
// but the aligned one.
template <class Keep, class Visit>
void for_each_turned_sample(const WrenchTable& table, double u1, Keep keep, Visit visit) {
  for (int iyaw = 1; iyaw < table.spec().yaw_count; ++iyaw) {
    const RelativeYaw yaw = RelativeYaw::of(table.yaw_at(iyaw));
    for (int iy = 0; iy < table.nxy(); ++iy)
      for (int ix = 0; ix < table.nxy(); ++ix) {
        const double x = table.x_at(ix), y = table.x_at(iy);
        if (std::abs(x) > u1 || std::abs(y) > u1 || !keep(std::abs(x), std::abs(y))) continue;
        visit(ix, iy, x, y, iyaw, yaw);
      }
  }
}

// One least-squares row on a profile's basis: amplitude * (m4, m8) * basis.
Row14 yaw_basis_row(double amplitude, double m4, double m8, const double basis[7]) {
  Row14 row;
  for (int m = 0; m < 7; ++m) {
    row[m] = amplitude * m4 * basis[m];
    row[7 + m] = amplitude * m8 * basis[m];
  }
  return row;
}

// An EdgeYawSeries from its 14 coefficients per slice (h4 then h8), each a quadratic in cz.
EdgeYawSeries yaw_series_over_cz(const std::vector<double>& czs, const std::array<std::vector<double>, 14>& coeff) {
  EdgeYawSeries e;
  for (int m = 0; m < 7; ++m) {
    e.c4[m] = fit_quadratic(czs, coeff[m]);
    e.c8[m] = fit_quadratic(czs, coeff[7 + m]);
  }
  return e;
}

// The edges' yaw terms h4_k, h8_k: per slice, the change of each force from the aligned one at every yaw sample,
// on the edge points, by linear least squares on f_k's basis at its fitted frequency (the amplitudes along the edge
// as in the aligned fit); then each coefficient a quadratic in cz.
void fit_edge_yaw_series(const WrenchTable& table, const std::vector<double>& czs, double u0, double u1,
                         HarmonicCoefficients& c) {
  const EdgeSeries* f[3] = {&c.f1, &c.f2, &c.f3};
  std::array<std::array<std::vector<double>, 14>, 3> coeff;
  const double tau = c.pole_pitch_m;
  for (size_t iz = 0; iz < czs.size(); ++iz) {
    const int icz = static_cast<int>(iz);
    const double cz = czs[iz];
    const auto [kx, ky, kz] = c.amplitudes(cz);
    std::array<Normal14, 3> ata;
    std::array<Row14, 3> atb;
    for (int k = 0; k < 3; ++k) {
      ata[k].setZero();
      atb[k].setZero();
    }
    auto edges = [u0](double ax, double ay) { return on_an_edge(ax, ay, u0); };
    for_each_turned_sample(table, u1, edges, [&](int ix, int iy, double x, double yy, int iyaw, const RelativeYaw& y) {
      const Wrench change = table.sample(ix, iy, icz, iyaw) - table.sample(ix, iy, icz, 0);
      const double sx = x < 0 ? -1 : 1, sy = yy < 0 ? -1 : 1;
      const double ex = M_PI * x / tau, ey = M_PI * yy / tau;
      // (force index, amplitude along the edge) for f1, f2, f3; u across the edge.
      const bool edge_y = std::abs(yy) > u0;
      const double u = edge_y ? std::abs(yy) : std::abs(x);
      const std::pair<int, double> target[3] = {
          edge_y ? std::pair{0, kx * std::cos(ex) * sy} : std::pair{1, ky * std::cos(ey) * sx},
          edge_y ? std::pair{1, ky * std::sin(ex)} : std::pair{0, kx * std::sin(ey)},
          edge_y ? std::pair{2, kz * std::sin(ex) * sy} : std::pair{2, kz * std::sin(ey) * sx}};
      for (int k = 0; k < 3; ++k) {
        double basis[7];
        f[k]->basis(u, cz, u0, u1, basis);
        const Row14 row = yaw_basis_row(target[k].second, y.c4 - 1, y.c8 - 1, basis);
        ata[k] += row * row.transpose();
        atb[k] += row * change[target[k].first];
      }
    });
    for (int k = 0; k < 3; ++k) {
      const Row14 h = ata[k].ldlt().solve(atb[k]);
      for (int m = 0; m < 14; ++m) coeff[k][m].push_back(h[m]);
    }
  }
  for (int k = 0; k < 3; ++k) c.yaw.edge[k] = yaw_series_over_cz(czs, coeff[k]);
}

// The edges' torque about the coil's axis: what the model so far misses of Tz's change with yaw on the edge points,
// on f3's basis times sin(4 psi) and sin(8 psi), by linear least squares per slice; then quadratics in cz.
void fit_edge_own_torque(const WrenchTable& table, const std::vector<double>& czs, double u0, double u1,
                         HarmonicCoefficients& c) {
  const HarmonicModel so_far(c);
  std::array<std::vector<double>, 14> coeff;
  const double tau = c.pole_pitch_m;
  for (size_t iz = 0; iz < czs.size(); ++iz) {
    const int icz = static_cast<int>(iz);
    const double cz = czs[iz], kz = c.amplitudes(cz).kz;
    Normal14 ata = Normal14::Zero();
    Row14 atb = Row14::Zero();
    auto edges = [u0](double ax, double ay) { return on_an_edge(ax, ay, u0); };
    for_each_turned_sample(table, u1, edges, [&](int ix, int iy, double x, double yy, int iyaw, const RelativeYaw& y) {
      const double missed = (table.sample(ix, iy, icz, iyaw)[5] - table.sample(ix, iy, icz, 0)[5]) -
                            (so_far.wrench(x, yy, cz, y)[5] - so_far.wrench(x, yy, cz, RelativeYaw{})[5]);
      const bool edge_y = std::abs(yy) > u0;
      const double amplitude = edge_y ? kz * std::sin(M_PI * x / tau) * (yy < 0 ? -1 : 1)
                                      : kz * std::sin(M_PI * yy / tau) * (x < 0 ? -1 : 1);
      double basis[7];
      c.f3.basis(edge_y ? std::abs(yy) : std::abs(x), cz, u0, u1, basis);
      const Row14 row = yaw_basis_row(amplitude, y.s4, y.s8, basis);
      ata += row * row.transpose();
      atb += row * missed;
    });
    const Row14 h = ata.ldlt().solve(atb);
    for (int m = 0; m < 14; ++m) coeff[m].push_back(h[m]);
  }
  c.yaw.edge_torque_z = yaw_series_over_cz(czs, coeff);
}

// Two unknowns per cz slice by least squares over the centre's turned samples, then each a quadratic in cz.
// add(ata, atb, ix, iy, x_m, y_m, icz, iyaw, yaw) accumulates one sample's rows.
template <class Add>
std::array<Quadratic, 2> center_pair_over_cz(const WrenchTable& table, const std::vector<double>& czs, double u0, Add add) {
  std::array<std::vector<double>, 2> per_slice;
  auto centre = [u0](double ax, double ay) { return ax <= u0 && ay <= u0; };
  for (size_t iz = 0; iz < czs.size(); ++iz) {
    const int icz = static_cast<int>(iz);
    Eigen::Matrix2d ata = Eigen::Matrix2d::Zero();
    Eigen::Vector2d atb = Eigen::Vector2d::Zero();
    for_each_turned_sample(table, u0, centre, [&](int ix, int iy, double x, double y, int iyaw, const RelativeYaw& yaw) {
      add(ata, atb, ix, iy, x, y, icz, iyaw, yaw);
    });
    const Eigen::Vector2d solution = ata.ldlt().solve(atb);
    for (int n = 0; n < 2; ++n) per_slice[n].push_back(solution[n]);
  }
  return {fit_quadratic(czs, per_slice[0]), fit_quadratic(czs, per_slice[1])};
}

// p and q of the own torque about the horizontal axes, in the centre: what the model so far misses of Tx and Ty,
// both fitted at once (Ty's terms are Tx's under the swap).
void fit_horizontal_own_torque(const WrenchTable& table, const std::vector<double>& czs, double u0,
                               HarmonicCoefficients& c) {
  const HarmonicModel so_far(c), aligned(c.aligned());
  const auto pq = center_pair_over_cz(table, czs, u0, [&](Eigen::Matrix2d& ata, Eigen::Vector2d& atb, int ix, int iy,
                                                           double x, double y, int icz, int iyaw, const RelativeYaw& yaw) {
    const double cz = czs[static_cast<size_t>(icz)];
    const Wrench f0 = aligned.wrench(x, y, cz, RelativeYaw{});
    const Wrench missed = table.sample(ix, iy, icz, iyaw) - so_far.wrench(x, y, cz, yaw);
    const Eigen::Vector2d row_x((yaw.c4 - 1) * f0[1], yaw.s4 * f0[0]), row_y(-(yaw.c4 - 1) * f0[0], yaw.s4 * f0[1]);
    ata += row_x * row_x.transpose() + row_y * row_y.transpose();
    atb += row_x * missed[3] + row_y * missed[4];
  });
  c.yaw.torque_xy_cos = pq[0];
  c.yaw.torque_xy_sin = pq[1];
}

// e_1, e_2 of the torque about the coil's axis, in the centre, where the array's harmonics are cleanest: what the
// gains leave of Tz against the aligned model's lift times sin(4 n psi).
void fit_center_own_torque(const WrenchTable& table, const std::vector<double>& czs, double u0,
                           HarmonicCoefficients& c) {
  const HarmonicModel scaled(c), aligned(c.aligned());
  c.yaw.torque_z = center_pair_over_cz(table, czs, u0, [&](Eigen::Matrix2d& ata, Eigen::Vector2d& atb, int ix, int iy,
                                                            double x, double y, int icz, int iyaw, const RelativeYaw& yaw) {
    const double cz = czs[static_cast<size_t>(icz)];
    const double fz0 = aligned.wrench(x, y, cz, RelativeYaw{})[2];
    const double residual = table.sample(ix, iy, icz, iyaw)[5] - scaled.wrench(x, y, cz, yaw)[5];
    const Eigen::Vector2d row(fz0 * yaw.s4, fz0 * yaw.s8);
    ata += row * row.transpose();
    atb += row * residual;
  });
}

}  // namespace

void fit_relative_yaw(const WrenchTable& table, const std::vector<double>& czs, double u0, double u1,
                      HarmonicCoefficients& c) {
  std::array<std::array<std::vector<double>, 2>, kGainCount> a;
  for (size_t iz = 0; iz < czs.size(); ++iz) {
    std::array<Eigen::Matrix2d, kGainCount> ata;
    std::array<Eigen::Vector2d, kGainCount> atb;
    for (int k = 0; k < kGainCount; ++k) {
      ata[k].setZero();
      atb[k].setZero();
    }
    for (int iyaw = 1; iyaw < table.spec().yaw_count; ++iyaw) {
      const auto sums = gain_sums(table, static_cast<int>(iz), iyaw, u0, u1);
      const RelativeYaw y = RelativeYaw::of(table.yaw_at(iyaw));
      const Eigen::Vector2d row(y.c4 - 1, y.c8 - 1);
      for (int k = 0; k < kGainCount; ++k) {
        ata[k] += row * row.transpose();
        atb[k] += row * (sums[k].num / sums[k].den - 1);
      }
    }
    for (int k = 0; k < kGainCount; ++k) {
      const Eigen::Vector2d an = ata[k].ldlt().solve(atb[k]);
      for (int n = 0; n < 2; ++n) a[k][n].push_back(an[n]);
    }
  }
  YawGain* gains[kGainCount] = {&c.yaw.center_xy, &c.yaw.center_z, &c.yaw.corner_xy, &c.yaw.corner_z};
  for (int k = 0; k < kGainCount; ++k)
    for (int n = 0; n < 2; ++n) (*gains[k])[n] = fit_quadratic(czs, a[k][n]);
  fit_edge_yaw_series(table, czs, u0, u1, c);
  fit_center_own_torque(table, czs, u0, c);
  fit_edge_own_torque(table, czs, u0, u1, c);
  fit_horizontal_own_torque(table, czs, u0, c);
}

}  // namespace mf::magnetics
