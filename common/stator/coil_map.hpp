#pragma once
// Where every coil of the stator is (thesis §4.4.2): from an ideal grid, from a section's four measured corner
// coils (the MagFloor: the coils of a section interpolated between them), or from every coil measured (the
// prototype). Coils are numbered per section, row-major (row along y, column along x), as on mf/coil_targets.
// The coil height under a point (eq. 4.11-4.16) interpolates between the four coils around it on this
// non-uniform map: the controller raises its z reference by it, and ILC corrects the measured z with it.
#include <vector>

#include <Eigen/Core>

#include "common/config/magfloor_config.pb.h"

namespace mf::stator {

struct Coil {
  int section_id;
  int index;                           // within the section, row * cols + col
  Eigen::Vector3d center_in_global_m;  // top centre of the winding
};

class CoilMap {
 public:
  static CoilMap from_config(const mf::config::Stator& stator);
  // A map of given coils (the plant's true positions, a test's skewed map).
  static CoilMap from_coils(std::vector<Coil> coils) {
    CoilMap map;
    map.coils_ = std::move(coils);
    return map;
  }
  const std::vector<Coil>& coils() const { return coils_; }

  // eq. 4.11-4.16 at (x, y). Where the point is not surrounded by coils on all four sides (past the outermost
  // coils), the missing ones are taken as the nearest coil that is there. Allocation-free.
  double height_at(double x_m, double y_m) const;

 private:
  std::vector<Coil> coils_;
};

}  // namespace mf::stator
