#include "common/magnetics/mesh_convergence.hpp"

#include <algorithm>

namespace mf::magnetics {

MeshConvergence mesh_convergence(const MagnetArray& array, const CoilWinding& winding, const MeshResolution& mesh,
                                 const Eigen::Vector3d& com) {
  const auto coarse = mesh_coil(winding, mesh);
  const auto fine = mesh_coil(winding, mesh.refined());
  const double edge = array.half_extent_m(), pitch = array.pole_pitch_m();
  struct Site {
    const char* region;
    double x, y;
  };
  const Site sites[] = {{"under a pole", pitch / 2, pitch / 2},
                        {"20 mm inside the edge", edge - 0.020, pitch / 4},
                        {"under the edge", edge, 0.0},
                        {"under the corner", edge, edge}};
  MeshConvergence study{coarse.size(), fine.size(), {}};
  double peak = 0;
  for (const Site& s : sites) {
    for (double gap : {0.001, 0.002, 0.006}) {
      ConvergenceRow r;
      r.region = s.region;
      r.gap_m = gap;
      for (double yaw : {0.0, 0.3}) {
        const CoilInMover c{s.x, s.y, -gap, yaw};
        const Wrench a = integrate_coil_wrench(coarse, array, c, com);
        const Wrench b = integrate_coil_wrench(fine, array, c, com);
        r.force_n_per_a = std::max(r.force_n_per_a, b.head<3>().norm());
        r.force_change_pct = std::max(r.force_change_pct, 100 * (a - b).head<3>().norm() / b.head<3>().norm());
        r.torque_change_pct = std::max(r.torque_change_pct, 100 * (a - b).tail<3>().norm() / b.tail<3>().norm());
        // Divided by the study's peak below.
        r.force_change_pct_of_peak = std::max(r.force_change_pct_of_peak, 100 * (a - b).head<3>().norm());
      }
      peak = std::max(peak, r.force_n_per_a);
      study.rows.push_back(r);
    }
  }
  for (auto& r : study.rows) r.force_change_pct_of_peak /= peak;
  return study;
}

}  // namespace mf::magnetics
