#pragma once
// The mover's magnets (thesis §3.1): a standard 2-D Halbach array with a 6 x 6 pole layout and 120 NdFeB magnets.
// Read as a 13 x 13 grid of square cells: the 36 cells with both indices odd hold vertically magnetised poles in
// an N/S checkerboard; the 84 cells with exactly one index even hold horizontally magnetised magnets pointing at
// the neighbouring pole whose magnetisation faces the coils (-z), which puts the strong side of the array below
// the mover; the 49 cells with both indices even are empty. Mover frame m: origin at the bottom centre of the
// array, magnets from z = 0 up to their height.
#include <vector>

#include <Eigen/Core>

namespace mf::magnetics {

struct Magnet {
  Eigen::Vector3d center_m;        // in the mover frame
  Eigen::Vector3d half_size_m;
  Eigen::Vector3d polarization_t;  // J = Br times the magnetisation direction
};

struct HalbachSpec {
  double cell_size_m = 0.0254;   // 1 in. cells: 330 mm across, pole pitch tau = 2 cells = 50.8 mm
  int cells_per_side = 13;
  double magnet_height_m = 0.010;
  double remanence_t = 0.95;     // effective (magnet_array.remanence_t in the schema: set from §6.2)
};

class MagnetArray {
 public:
  static MagnetArray halbach(const HalbachSpec& spec);

  // B (T) at a point in the mover frame: the sum over every magnet's nodes (eq. 2.5).
  Eigen::Vector3d field(const Eigen::Vector3d& point_in_mover) const;

  const std::vector<Magnet>& magnets() const { return magnets_; }
  double pole_pitch_m() const { return 2.0 * spec_.cell_size_m; }
  double half_extent_m() const { return 0.5 * spec_.cell_size_m * spec_.cells_per_side; }
  double height_m() const { return spec_.magnet_height_m; }
  // Magnet mass for a density (NdFeB about 7500 kg/m^3).
  double magnet_mass_kg(double density_kg_per_m3) const;

 private:
  HalbachSpec spec_;
  std::vector<Magnet> magnets_;
};

}  // namespace mf::magnetics
