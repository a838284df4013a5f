#include "common/plant/stator_surface.hpp"

#include <algorithm>
#include <cmath>

namespace mf::plant {

StatorSurface::StatorSurface(const mf::stator::CoilMap& map, double bobbin_gap_m, double cover_sheet_m, double step_m)
    : step_(step_m), bobbin_gap_m_(bobbin_gap_m), cover_sheet_m_(cover_sheet_m) {
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const auto& c : map.coils()) {
    xmin = std::min(xmin, c.center_in_global_m.x());
    xmax = std::max(xmax, c.center_in_global_m.x());
    ymin = std::min(ymin, c.center_in_global_m.y());
    ymax = std::max(ymax, c.center_in_global_m.y());
  }
  const double margin = 0.05;  // the cover sheet reaches past the outermost coil centres
  x0_ = xmin - margin;
  y0_ = ymin - margin;
  nx_ = static_cast<int>(std::ceil((xmax - xmin + 2 * margin) / step_)) + 1;
  ny_ = static_cast<int>(std::ceil((ymax - ymin + 2 * margin) / step_)) + 1;
  height_.resize(static_cast<size_t>(nx_) * ny_);
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) height_[static_cast<size_t>(j) * nx_ + i] = map.height_at(x0_ + i * step_, y0_ + j * step_);
}

double StatorSurface::coil_top_at(double x, double y) const {
  const double fx = std::clamp((x - x0_) / step_, 0.0, nx_ - 1.0), fy = std::clamp((y - y0_) / step_, 0.0, ny_ - 1.0);
  const int i = std::min(static_cast<int>(fx), std::max(nx_ - 2, 0)), j = std::min(static_cast<int>(fy), std::max(ny_ - 2, 0));
  if (nx_ < 2 || ny_ < 2) return height_[0];
  const double tx = fx - i, ty = fy - j;
  const size_t o = static_cast<size_t>(j) * nx_ + i;
  return (1 - ty) * ((1 - tx) * height_[o] + tx * height_[o + 1]) + ty * ((1 - tx) * height_[o + nx_] + tx * height_[o + nx_ + 1]);
}

}  // namespace mf::plant
