#pragma once
// How far the ground truth's quadrature (coil_integration.hpp) is from converged, by region of the array, gap and
// yaw (issue 23): each placement's wrench with a mesh and with that mesh refined once (MeshResolution::refined).
// The change is the coarser mesh's error, within the refined one's own (measured once against a twice-refined
// mesh, 192000 points: at most a fifth of it). Reported in deploy/magnetics/REPORT.md by magfloor-magnetics fit.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/magnetics/coil_integration.hpp"
#include "common/magnetics/magnet_array.hpp"

namespace mf::magnetics {

// One site at one gap, the worse of the two yaws in each figure.
struct ConvergenceRow {
  std::string region;       // "under a pole", "20 mm inside the edge", "under the edge", "under the corner"
  double gap_m = 0;         // from the array's underside to the winding's top
  double force_n_per_a = 0;          // |F| with the refined mesh
  double force_change_pct = 0;       // |F(mesh) - F(refined)| / |F(refined)|
  double torque_change_pct = 0;      // the same for the torque
  double force_change_pct_of_peak = 0;  // |F(mesh) - F(refined)| against the largest |F| of the study
};

struct MeshConvergence {
  size_t points = 0, refined_points = 0;  // of the mesh and of it refined once
  std::vector<ConvergenceRow> rows;       // four sites x gaps of 1, 2 and 6 mm, each over yaw 0 and 0.3 rad
};

MeshConvergence mesh_convergence(const MagnetArray& array, const CoilWinding& winding, const MeshResolution& mesh,
                                 const Eigen::Vector3d& center_of_mass_in_mover);

}  // namespace mf::magnetics
