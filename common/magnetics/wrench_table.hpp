#pragma once
// The ground-truth wrench of one coil per ampere, sampled over the working volume and interpolated: what the plant
// simulator uses for the "true" magnetics (thesis §2.3), where direct integration would be far too slow.
// Samples: coil centre (cx, cy) on a square grid across and beyond the array's footprint, cz (top of the winding
// below the array) from 0.5 mm to 12.5 mm, and relative yaw over a quarter turn (the square coil repeats every
// 90 degrees). Interpolation: Catmull-Rom cubic in cx and cy, linear in cz and yaw. Generated once by
// `./magfloor magnetics` into the cache and checked against direct integration (see its report).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "common/magnetics/coil_integration.hpp"
#include "common/magnetics/magnet_array.hpp"
#include "common/magnetics/wrench.hpp"

namespace mf::magnetics {

struct WrenchTableSpec {
  double half_range_xy_m = 0.246;  // the array's half width 165 mm + a coil (37.5 mm) + margin
  double step_xy_m = 0.006;
  double cz_top_m = -0.0005;       // gap 0.5 mm
  double cz_step_m = 0.001;
  int cz_count = 13;               // down to 12.5 mm
  int yaw_count = 12;              // 7.5 degree steps over [0, 90)
};

// Everything the table's numbers depend on: a table made for other parameters is stale.
struct MagneticsModelSpec {
  HalbachSpec magnets;
  CoilWinding winding;
  MeshResolution mesh;
  double center_of_mass_z_m = 0.006;  // torque reference point, on the mover's axis
  uint64_t fingerprint() const;
};

class WrenchTable {
 public:
  using Progress = std::function<void(double fraction)>;
  static WrenchTable generate(const MagneticsModelSpec& model, const WrenchTableSpec& spec, const Progress& progress);
  // Throws std::runtime_error naming the file and what is wrong (missing, truncated, other parameters).
  static WrenchTable load(const std::filesystem::path& file, uint64_t expected_fingerprint);
  void save(const std::filesystem::path& file) const;

  // Interpolated wrench per ampere; zero beyond the sampled xy range (the coil is then far outside the array);
  // cz is clamped to the sampled range (callers check the model's valid cz range themselves).
  Wrench lookup(const CoilInMover& coil) const;
  // The stored sample at grid indices (for fitting and tests).
  Wrench sample(int ix, int iy, int icz, int iyaw) const;
  double x_at(int ix) const { return -spec_.half_range_xy_m + ix * spec_.step_xy_m; }
  double cz_at(int icz) const { return spec_.cz_top_m - icz * spec_.cz_step_m; }
  double yaw_at(int iyaw) const;
  int nxy() const { return nxy_; }
  const WrenchTableSpec& spec() const { return spec_; }
  uint64_t fingerprint() const { return fingerprint_; }

 private:
  size_t offset(int ix, int iy, int icz, int iyaw) const {
    return ((((static_cast<size_t>(iyaw) * spec_.cz_count + icz) * nxy_ + iy) * nxy_) + ix) * 6;
  }
  WrenchTableSpec spec_;
  uint64_t fingerprint_ = 0;
  int nxy_ = 0;
  std::vector<float> data_;
};

// Where generated magnetics data lives: $MAGFLOOR_CACHE_DIR, else $XDG_CACHE_HOME/magfloor or ~/.cache/magfloor
// (shared by every checkout on the machine), else .cache/ in the source tree.
std::filesystem::path magnetics_cache_dir();
std::filesystem::path default_table_path(uint64_t fingerprint);

}  // namespace mf::magnetics
