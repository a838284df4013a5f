#pragma once
// Ground-truth force and torque of one square air-core coil on the mover (thesis §2.3, eq. 2.6-2.7): the Lorentz
// force density J x B integrated numerically over the winding volume, B from the magnetic nodes of every magnet.
//
// The winding: a square annulus (outer width W, inner width w) of height H, N turns, the current density uniform
// over the cross-section, J = N I / (t H) with t = (W - w) / 2, flowing counter-clockwise seen from +z for I > 0.
// Each turn is a square of half-side s in [w/2, W/2]; the volume is integrated by Gauss-Legendre quadrature in s,
// along each side of the turn, and in depth over sub-intervals that shrink towards the top of the winding, where
// the field of the nearby magnets changes fastest. The coil's tilt relative to the mover (below 1 degree in
// operation) is neglected; its position and yaw are exact.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "common/magnetics/magnet_array.hpp"
#include "common/magnetics/wrench.hpp"

namespace mf::magnetics {

struct CoilWinding {
  double outer_width_m = 0.075;   // §3.1
  double inner_width_m = 0.025;   // the aluminium square core; 972 turns of 16 AWG fill the rest at ~80 %
  double height_m = 0.0865;       // §3.1
  double turns = 972;             // §3.1
};

// Quadrature resolution: points across the winding (in s), along each side, and per depth sub-interval.
// Refined once, the default's wrench changes (common/magnetics/mesh_convergence.hpp, deploy/magnetics/REPORT.md):
// under the array and up to 20 mm inside its edge by under 0.4 % down to a 1 mm gap (0.02 % at 6 mm); under the
// edge and the corner themselves, where the net force is small (0.4-0.5 N/A against 4.8 under a pole), by up to
// 3.5 % of it at a 1 mm gap, 2 % at 2 mm and 0.2 % at 6 mm: under 0.3 % of the largest force at any gap. The
// table (wrench_table.hpp) uses the default; what a finer mesh would change is within its interpolation error.
struct MeshResolution {
  int across = 6;
  int along = 10;
  int depth_per_interval = 3;
  int depth_intervals = 6;

  MeshResolution refined() const { return {across * 2, along * 2, depth_per_interval + 1, depth_intervals + 2}; }
};

// One quadrature point of the winding in the coil's own frame (origin at the top centre, z down is negative):
// position, current direction, and weight so that sum(weight * dir) is the current-times-length per ampere.
struct CurrentElement {
  Eigen::Vector3d position_in_coil_m;
  Eigen::Vector3d direction;
  double weight_m;  // A*m per A of coil current: N/(t H) * dV
};

std::vector<CurrentElement> mesh_coil(const CoilWinding& winding, const MeshResolution& resolution);

// eq. 2.6 and 2.7 for a coil at `coil` carrying 1 A. `field` is anything with field(point_in_mover) -> B: the
// exact MagnetArray, or a FieldMap standing in for it. `center_of_mass_in_mover` is the torque's reference point.
template <class Field>
Wrench integrate_coil_wrench(const std::vector<CurrentElement>& mesh, const Field& field, const CoilInMover& coil,
                             const Eigen::Vector3d& center_of_mass_in_mover) {
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(coil.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d origin(coil.cx_m, coil.cy_m, coil.cz_m);
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  for (const auto& e : mesh) {
    const Eigen::Vector3d p = origin + rot * e.position_in_coil_m;
    const Eigen::Vector3d dl = e.weight_m * (rot * e.direction);
    const Eigen::Vector3d df = -dl.cross(field.field(p));  // eq. 2.6: the reaction on the mover
    force += df;
    torque += (p - center_of_mass_in_mover).cross(df);     // eq. 2.7
  }
  Wrench w;
  w << force, torque;
  return w;
}

}  // namespace mf::magnetics
