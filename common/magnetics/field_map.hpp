#pragma once
// The array's field sampled on a regular grid below the mover, to integrate thousands of coil positions quickly
// when the ground-truth table is built. Built exactly: every grid point is the sum of the magnetic-nodes field of
// every magnet (eq. 2.5). Because the grid spacing divides the cell size, every magnet sees the grid at the same
// offsets, so each magnet type's field is evaluated once per layer on an offset grid and shifted into place.
// Between grid points the field is interpolated trilinearly; its error is measured against the exact field.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "common/magnetics/magnet_array.hpp"

namespace mf::magnetics {

struct FieldMapSpec {
  double half_width_m = 0.30;       // x and y from -half_width to +half_width
  int points_per_cell = 16;         // xy spacing = cell size / points_per_cell
  std::vector<double> z_levels_m;   // increasing, in the mover frame (negative: below the array)
};

class FieldMap {
 public:
  FieldMap(const MagnetArray& array, const HalbachSpec& spec, const FieldMapSpec& map_spec);
  Eigen::Vector3d field(const Eigen::Vector3d& point_in_mover) const {
    const double fx = (point_in_mover.x() - x0_) * inv_spacing_;
    const double fy = (point_in_mover.y() - x0_) * inv_spacing_;
    const int ix = std::clamp(static_cast<int>(std::floor(fx)), 0, nx_ - 2);
    const int iy = std::clamp(static_cast<int>(std::floor(fy)), 0, ny_ - 2);
    const auto zit = std::upper_bound(z_.begin(), z_.end(), point_in_mover.z());
    const int iz = std::clamp(static_cast<int>(zit - z_.begin()) - 1, 0, static_cast<int>(z_.size()) - 2);
    const float tx = static_cast<float>(fx - ix), ty = static_cast<float>(fy - iy);
    const float tz = static_cast<float>((point_in_mover.z() - z_[iz]) / (z_[iz + 1] - z_[iz]));
    Eigen::Vector3f b = Eigen::Vector3f::Zero();
    for (int dy = 0; dy < 2; ++dy) {
      for (int dx = 0; dx < 2; ++dx) {
        const float wxy = (dy ? ty : 1 - ty) * (dx ? tx : 1 - tx);
        const size_t o = index(ix + dx, iy + dy, iz);
        b += wxy * ((1 - tz) * grid_[o] + tz * grid_[o + 1]);
      }
    }
    return b.cast<double>();
  }
  double spacing_m() const { return spacing_; }

 private:
  // z fastest: a point and its depth neighbours share cache lines, and the coil mesh walks depth innermost.
  size_t index(int ix, int iy, int iz) const { return (static_cast<size_t>(iy) * nx_ + ix) * nz_ + iz; }
  double spacing_ = 0;
  double inv_spacing_ = 0;
  double x0_ = 0;
  int nx_ = 0, ny_ = 0, nz_ = 0;
  std::vector<double> z_;
  std::vector<Eigen::Vector3f> grid_;
};

// Depth levels that follow the field: dense just below the array, sparse deep down.
std::vector<double> graded_levels(double top_m, double bottom_m, double first_step_m, double growth);

}  // namespace mf::magnetics
