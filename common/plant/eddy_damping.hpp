#pragma once
// Eddy-current drag from the stator's aluminium cover sheet (thesis §6.3, §7.2, §8.4: it resists fast motion
// and grows with speed). Thin-sheet limit: at speeds far below w = 2 / (mu0 sigma d) (about 35 m/s for 1.8 mm of
// aluminium) a sheet of conductivity sigma and thickness d moving at v relative to the array's field drags with
// F = -c v, c_z = sigma d Integral(Bz^2 dA) over the sheet's plane, and the horizontal coefficients split c_z by
// the field's wave-vector directions: c_x = c_y = c_z / 2 for the symmetric Halbach array. Rotations drag the
// same way, each area element with its own velocity: yaw with sigma d / 2 Integral(Bz^2 r^2), roll and pitch with
// sigma d Integral(Bz^2 y^2) and Integral(Bz^2 x^2).
// Integral(Bz^2 dA) and its second moments are evaluated from the magnet model (eq. 2.5) on planes at depths
// from 0.5 mm to 20 mm below the array, once, and cached; a tilted mover sees the sheet at a depth that changes
// across it, which raises the integral by the second-order term of the field's exponential decay.
#include <filesystem>
#include <vector>

#include "common/magnetics/magnet_array.hpp"

namespace mf::plant {

struct SheetMoments {
  double bz2 = 0;   // Integral Bz^2 dA, T^2 m^2
  double bz2_xx = 0;  // Integral Bz^2 x^2 dA, T^2 m^4
  double bz2_yy = 0;
  double decay_per_m = 0;  // -d ln(bz2) / d depth
};

class EddyDamping {
 public:
  EddyDamping() = default;
  // Evaluates the field integrals (a few seconds) or reads them from `cache_file` when it holds the same ones.
  EddyDamping(const mf::magnetics::MagnetArray& array, double conductivity_s_per_m, double thickness_m,
              const std::filesystem::path& cache_file);
  // The moments at a depth below the array's bottom (m), interpolated log-linearly between the sampled planes.
  SheetMoments moments_at(double depth_m) const;
  // c_z (N s/m) for a sheet at `depth_m` under an array tilted by slopes (dz/dx, dz/dy) of the sheet plane.
  double vertical_coefficient(double depth_m, double slope_x = 0, double slope_y = 0) const;

  struct Drag {
    double cx = 0, cy = 0, cz = 0;         // N s/m
    double c_roll = 0, c_pitch = 0, c_yaw = 0;  // N m s/rad
  };
  Drag coefficients(double depth_m, double slope_x, double slope_y) const;
  double sigma_d() const { return sigma_d_; }

  static constexpr double kFirstDepthM = 0.0005, kDepthStepM = 0.0005;
  static constexpr int kDepths = 40;  // to 20 mm

 private:
  double sigma_d_ = 0;
  std::vector<SheetMoments> table_;
};

}  // namespace mf::plant
