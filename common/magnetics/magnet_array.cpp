#include "common/magnetics/magnet_array.hpp"

#include <stdexcept>

#include "common/magnetics/cuboid_field.hpp"

namespace mf::magnetics {
namespace {

// Sign of the vertical pole at odd grid indices (i, j): +1 magnetised up (+z), -1 down (towards the coils), in a
// checkerboard. Defined for the virtual poles just outside the array too (i = -1 or n), so that the edge magnets
// follow the same rule as the inner ones.
int pole_sign(int i, int j) {
  const int ki = (i + 1) / 2 - 1;  // pole index, floor((i - 1) / 2) for i >= -1
  const int kj = (j + 1) / 2 - 1;
  return ((ki + kj) % 2 + 2) % 2 == 0 ? 1 : -1;
}

}  // namespace

MagnetArray MagnetArray::halbach(const HalbachSpec& spec) {
  if (spec.cells_per_side < 3 || spec.cells_per_side % 2 == 0)
    throw std::invalid_argument("a Halbach array needs an odd number of cells per side (13 for 6 x 6 poles)");
  MagnetArray a;
  a.spec_ = spec;
  const int n = spec.cells_per_side;
  const double c = spec.cell_size_m;
  const double h = spec.magnet_height_m;
  const Eigen::Vector3d half(c / 2, c / 2, h / 2);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const bool i_odd = i % 2 == 1;
      const bool j_odd = j % 2 == 1;
      if (!i_odd && !j_odd) continue;  // both even: empty cell
      Eigen::Vector3d dir = Eigen::Vector3d::Zero();
      if (i_odd && j_odd) {
        dir.z() = pole_sign(i, j);
      } else if (!i_odd) {
        // Between poles (i-1, j) and (i+1, j) along x: point at the one magnetised towards the coils (-z).
        dir.x() = (pole_sign(i + 1, j) < 0) ? 1.0 : -1.0;
      } else {
        dir.y() = (pole_sign(i, j + 1) < 0) ? 1.0 : -1.0;
      }
      const Eigen::Vector3d center((i - (n - 1) / 2.0) * c, (j - (n - 1) / 2.0) * c, h / 2);
      a.magnets_.push_back({center, half, spec.remanence_t * dir});
    }
  }
  return a;
}

Eigen::Vector3d MagnetArray::field(const Eigen::Vector3d& p) const {
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& m : magnets_) b += cuboid_field(m.half_size_m, m.polarization_t, p - m.center_m);
  return b;
}

double MagnetArray::magnet_mass_kg(double density) const {
  double v = 0;
  for (const auto& m : magnets_) v += 8.0 * m.half_size_m.prod();
  return v * density;
}

}  // namespace mf::magnetics
