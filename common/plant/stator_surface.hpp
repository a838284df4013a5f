#pragma once
// Where the stator's top is: the cover sheet over the coils (thesis §6.4: winding top + 1.5 mm bobbin gap + the
// 1.8 mm (prototype) or 1.3 mm (MagFloor) aluminium sheet), following the true coil heights, which vary by about
// +-2 mm between the MagFloor's sections (§4.4.2). Sampled once on a grid from the coil map's eq. 4.11-4.16
// interpolation, so a lookup in the 10 kHz step is a bilinear read, not a scan over the coils.
#include <vector>

#include "common/stator/coil_map.hpp"

namespace mf::plant {

class StatorSurface {
 public:
  StatorSurface() = default;
  StatorSurface(const mf::stator::CoilMap& true_map, double bobbin_gap_m, double cover_sheet_m, double step_m = 0.01);
  // Height of the winding tops under (x, y); clamped to the stator's footprint.
  double coil_top_at(double x_m, double y_m) const;
  double cover_top_at(double x_m, double y_m) const { return coil_top_at(x_m, y_m) + bobbin_gap_m_ + cover_sheet_m_; }
  // Mid-plane of the cover sheet: where the eddy currents flow.
  double sheet_mid_at(double x_m, double y_m) const { return coil_top_at(x_m, y_m) + bobbin_gap_m_ + 0.5 * cover_sheet_m_; }
  double cover_sheet_m() const { return cover_sheet_m_; }

 private:
  double x0_ = 0, y0_ = 0, step_ = 0.01;
  int nx_ = 1, ny_ = 1;
  std::vector<double> height_{0.0};
  double bobbin_gap_m_ = 0.0015, cover_sheet_m_ = 0.0018;
};

}  // namespace mf::plant
