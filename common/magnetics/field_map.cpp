#include "common/magnetics/field_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "common/magnetics/cuboid_field.hpp"

namespace mf::magnetics {

std::vector<double> graded_levels(double top, double bottom, double first, double growth) {
  std::vector<double> z{top};
  double step = first;
  while (z.back() - step > bottom) {
    z.push_back(z.back() - step);
    step *= growth;
  }
  z.push_back(bottom);
  std::reverse(z.begin(), z.end());
  return z;
}

FieldMap::FieldMap(const MagnetArray& array, const HalbachSpec& spec, const FieldMapSpec& ms) : z_(ms.z_levels_m) {
  if (z_.size() < 2) throw std::invalid_argument("a field map needs at least two z levels");
  spacing_ = spec.cell_size_m / ms.points_per_cell;
  inv_spacing_ = 1.0 / spacing_;
  const int half_n = static_cast<int>(std::ceil(ms.half_width_m / spacing_));
  nx_ = ny_ = 2 * half_n + 1;
  x0_ = -half_n * spacing_;
  nz_ = static_cast<int>(z_.size());
  const size_t layer = static_cast<size_t>(nx_) * ny_;
  grid_.assign(layer * z_.size(), Eigen::Vector3f::Zero());

  // Offsets of map points from a magnet centre span the map plus the array: kernel grid of kn x kn points.
  const int max_shift = static_cast<int>(std::lround(array.half_extent_m() / spacing_)) + 1;
  const int kn = nx_ + 2 * max_shift;
  const int kc = kn / 2;  // kernel index of zero offset
  const Eigen::Vector3d half = array.magnets().front().half_size_m;

  auto build_layer = [&](size_t iz) {
    std::vector<Eigen::Vector3f> kx(static_cast<size_t>(kn) * kn), ky(kx.size()), kz(kx.size());
    const double dz = z_[iz] - array.height_m() / 2;
    for (int j = 0; j < kn; ++j) {
      for (int i = 0; i < kn; ++i) {
        const Eigen::Vector3d off((i - kc) * spacing_, (j - kc) * spacing_, dz);
        const size_t k = static_cast<size_t>(j) * kn + i;
        kx[k] = cuboid_field(half, {1, 0, 0}, off).cast<float>();
        ky[k] = cuboid_field(half, {0, 1, 0}, off).cast<float>();
        kz[k] = cuboid_field(half, {0, 0, 1}, off).cast<float>();
      }
    }
    for (const auto& m : array.magnets()) {
      const int sx = static_cast<int>(std::lround(m.center_m.x() / spacing_));
      const int sy = static_cast<int>(std::lround(m.center_m.y() / spacing_));
      const auto& kernel = m.polarization_t.x() != 0 ? kx : m.polarization_t.y() != 0 ? ky : kz;
      const float j = static_cast<float>(m.polarization_t.x() + m.polarization_t.y() + m.polarization_t.z());
      for (int iy = 0; iy < ny_; ++iy) {
        // map point (ix, iy) sits at x0 + ix*spacing; its offset from the magnet is (ix - half_n - sx) cells.
        const int ky_idx = iy - half_n - sy + kc;
        for (int ix = 0; ix < nx_; ++ix) {
          const int kx_idx = ix - half_n - sx + kc;
          const Eigen::Vector3f& b = kernel[static_cast<size_t>(ky_idx) * kn + kx_idx];
          grid_[index(ix, iy, static_cast<int>(iz))] += j * b;
        }
      }
    }
  };
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (size_t iz = t; iz < z_.size(); iz += threads) build_layer(iz);
    });
  for (auto& th : pool) th.join();
}

}  // namespace mf::magnetics
