#include "common/stator/coil_map.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace mf::stator {
namespace {

Eigen::Vector3d vec(const mf::config::Vec3& v) { return {v.x_m(), v.y_m(), v.z_m()}; }

}  // namespace

CoilMap CoilMap::from_config(const mf::config::Stator& stator) {
  CoilMap map;
  for (const auto& s : stator.sections()) {
    const int rows = static_cast<int>(s.rows()), cols = static_cast<int>(s.cols());
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        Eigen::Vector3d p;
        if (s.has_grid()) {
          p = vec(s.grid().origin()) + Eigen::Vector3d(c * s.grid().pitch_x_m(), r * s.grid().pitch_y_m(), 0);
        } else if (s.has_corners()) {
          // Bilinear between the four measured corner coils (§4.4.2).
          const double u = cols > 1 ? static_cast<double>(c) / (cols - 1) : 0.0;
          const double v = rows > 1 ? static_cast<double>(r) / (rows - 1) : 0.0;
          const auto& k = s.corners();
          p = (1 - u) * (1 - v) * vec(k.first_row_first_col()) + u * (1 - v) * vec(k.first_row_last_col()) +
              (1 - u) * v * vec(k.last_row_first_col()) + u * v * vec(k.last_row_last_col());
        } else if (s.has_measured()) {
          p = vec(s.measured().coil(r * cols + c));
        } else {
          throw std::invalid_argument("section " + std::to_string(s.id()) + " has no coil placement");
        }
        map.coils_.push_back({static_cast<int>(s.id()), r * cols + c, p});
      }
    }
  }
  return map;
}

double CoilMap::height_at(double xr, double yr) const {
  // The nearest coil in each quadrant around the point: top-left, top-right, bottom-left, bottom-right.
  const Coil* q[4] = {nullptr, nullptr, nullptr, nullptr};
  double best[4];
  for (double& b : best) b = std::numeric_limits<double>::infinity();
  const Coil* nearest = nullptr;
  double nearest_d = std::numeric_limits<double>::infinity();
  for (const Coil& c : coils_) {
    const double dx = c.center_in_global_m.x() - xr, dy = c.center_in_global_m.y() - yr;
    const double d = dx * dx + dy * dy;
    const int k = (dy >= 0 ? 0 : 2) + (dx >= 0 ? 1 : 0);  // 0 tl, 1 tr, 2 bl, 3 br
    if (d < best[k]) {
      best[k] = d;
      q[k] = &c;
    }
    if (d < nearest_d) {
      nearest_d = d;
      nearest = &c;
    }
  }
  if (!nearest) return 0.0;
  for (auto& c : q)
    if (!c) c = nearest;
  const Eigen::Vector3d tl = q[0]->center_in_global_m, tr = q[1]->center_in_global_m, bl = q[2]->center_in_global_m,
                        br = q[3]->center_in_global_m;
  auto ratio = [](double num, double den) { return std::abs(den) > 1e-12 ? num / den : 0.0; };
  const double yt = tl.y() + ratio(xr - tl.x(), tr.x() - tl.x()) * (tr.y() - tl.y());  // eq. 4.11a
  const double yb = bl.y() + ratio(xr - bl.x(), br.x() - bl.x()) * (br.y() - bl.y());  // eq. 4.11b
  const double ky = ratio(yt - yr, yt - yb);                                           // eq. 4.12
  const double xl = bl.x() + ratio(yr - bl.y(), tl.y() - bl.y()) * (tl.x() - bl.x());  // eq. 4.13a
  const double xrr = br.x() + ratio(yr - br.y(), tr.y() - br.y()) * (tr.x() - br.x()); // eq. 4.13b
  const double kx = ratio(xr - xl, xrr - xl);                                          // eq. 4.14
  return (1 - kx) * (1 - ky) * tl.z() + kx * (1 - ky) * tr.z() + (1 - kx) * ky * bl.z() + kx * ky * br.z();  // 4.15-16
}

}  // namespace mf::stator
