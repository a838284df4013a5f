#pragma once
// Coil selection (thesis §4.3, Fig. 4.5): a coil is active when its centre lies within the activation square
// (16 in. across) centred on the mover and turning with its yaw. At most 36 are kept (the fixed width of Gamma);
// should more qualify, the nearest to the mover's centre are kept. Allocation-free.
#include <array>

#include "common/magnetics/wrench_matrix.hpp"
#include "common/stator/coil_map.hpp"

namespace mf::control {

inline constexpr int kMaxActive = mf::magnetics::kMaxActiveCoils;

struct ActiveCoils {
  int count = 0;
  std::array<int, kMaxActive> map_index{};   // into CoilMap::coils()
  std::array<int, kMaxActive> section_id{};
  std::array<int, kMaxActive> coil_index{};  // within the section
  mf::magnetics::CoilSet coils;               // their centres in global coordinates
};

class CoilSelector {
 public:
  void configure(const mf::stator::CoilMap* map, double square_side_m, int max_active);
  // The coils active for a mover at (x, y) with yaw gamma, in global coordinates.
  void select(double x_m, double y_m, double gamma_rad, ActiveCoils& out) const;

 private:
  const mf::stator::CoilMap* map_ = nullptr;
  double half_side_m_ = 0.2032;
  int max_active_ = kMaxActive;
};

}  // namespace mf::control
