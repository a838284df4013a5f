#include "common/magnetics/coil_integration.hpp"

#include <cmath>


namespace mf::magnetics {
namespace {

// Gauss-Legendre nodes and weights on [-1, 1] by Newton iteration on the Legendre polynomial.
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    double pp = 0;
    for (int it = 0; it < 100; ++it) {
      double p1 = 1, p2 = 0;
      for (int j = 0; j < n; ++j) {
        const double p3 = p2;
        p2 = p1;
        p1 = ((2.0 * j + 1.0) * z * p2 - j * p3) / (j + 1.0);
      }
      pp = n * (z * p1 - p2) / (z * z - 1.0);
      const double dz = p1 / pp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    x[i] = -z;
    x[n - 1 - i] = z;
    w[i] = w[n - 1 - i] = 2.0 / ((1.0 - z * z) * pp * pp);
  }
}

// Depth sub-intervals [top, bottom] in metres below the winding top, each twice as long as the one above it.
std::vector<std::pair<double, double>> depth_intervals(double height, int count) {
  std::vector<std::pair<double, double>> out;
  const double first = height / (std::pow(2.0, count) - 1.0);
  double top = 0;
  for (int k = 0; k < count; ++k) {
    const double bottom = (k == count - 1) ? height : top + first * std::pow(2.0, k);
    out.emplace_back(top, bottom);
    top = bottom;
  }
  return out;
}

}  // namespace

std::vector<CurrentElement> mesh_coil(const CoilWinding& c, const MeshResolution& r) {
  std::vector<double> xs, ws, xu, wu, xz, wz;
  gauss_legendre(r.across, xs, ws);
  gauss_legendre(r.along, xu, wu);
  gauss_legendre(r.depth_per_interval, xz, wz);
  const double s0 = c.inner_width_m / 2, s1 = c.outer_width_m / 2;
  const double t = s1 - s0;
  const double density = c.turns / (t * c.height_m);  // turns per m^2 of cross-section: J / I
  std::vector<CurrentElement> mesh;
  const auto intervals = depth_intervals(c.height_m, r.depth_intervals);
  // Depth innermost: consecutive points differ only in depth (cache-friendly for a FieldMap).
  for (int is = 0; is < r.across; ++is) {
    const double s = s0 + t * (xs[is] + 1) / 2;
    const double wss = ws[is] * t / 2;
    for (int iu = 0; iu < r.along; ++iu) {
      const double u = s * xu[iu];
      const double wuu = wu[iu] * s;
      // Four sides of the turn of half-side s, counter-clockwise seen from +z.
      const std::pair<Eigen::Vector2d, Eigen::Vector2d> sides[4] = {
          {{s, u}, {0, 1}}, {{-u, s}, {-1, 0}}, {{-s, -u}, {0, -1}}, {{u, -s}, {1, 0}}};
      for (const auto& [xy, dir] : sides) {
        for (const auto& [top, bottom] : intervals) {
          for (int iz = 0; iz < r.depth_per_interval; ++iz) {
            const double z = -(top + (bottom - top) * (xz[iz] + 1) / 2);
            const double wzz = wz[iz] * (bottom - top) / 2;
            mesh.push_back({{xy.x(), xy.y(), z}, {dir.x(), dir.y(), 0}, density * wss * wuu * wzz});
          }
        }
      }
    }
  }
  return mesh;
}

}  // namespace mf::magnetics
