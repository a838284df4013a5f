#include "common/control/coil_selection.hpp"

#include <algorithm>
#include <cmath>

namespace mf::control {

void CoilSelector::configure(const mf::stator::CoilMap* map, double square_side_m, int max_active) {
  map_ = map;
  half_side_m_ = 0.5 * square_side_m;
  max_active_ = std::clamp(max_active, 1, kMaxActive);
}

void CoilSelector::select(double x, double y, double gamma, ActiveCoils& out) const {
  out.count = 0;
  if (!map_) return;
  const double c = std::cos(gamma), s = std::sin(gamma);
  std::array<double, kMaxActive> distance{};
  const auto& coils = map_->coils();
  for (int k = 0; k < static_cast<int>(coils.size()); ++k) {
    const Eigen::Vector3d& p = coils[k].center_in_global_m;
    const double dx = p.x() - x, dy = p.y() - y;
    // The offset in the square's own axes (turned by -gamma).
    const double u = c * dx + s * dy, v = -s * dx + c * dy;
    if (std::abs(u) > half_side_m_ || std::abs(v) > half_side_m_) continue;
    const double d = dx * dx + dy * dy;
    int slot = out.count;
    if (out.count == max_active_) {  // full: replace the farthest if this one is nearer
      slot = static_cast<int>(std::max_element(distance.begin(), distance.begin() + out.count) - distance.begin());
      if (distance[slot] <= d) continue;
    } else {
      ++out.count;
    }
    distance[slot] = d;
    out.map_index[slot] = k;
    out.section_id[slot] = coils[k].section_id;
    out.coil_index[slot] = coils[k].index;
    out.coils.position_in_global.col(slot) = p;
  }
  out.coils.count = out.count;
}

}  // namespace mf::control
