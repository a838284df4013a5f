#pragma once
// The magnetic nodes method (thesis §2.3, eq. 2.4-2.5, after Bancel): the flux density of a uniformly polarised
// cuboid magnet from the magnetic charges at its eight corners.
#include <Eigen/Core>

namespace mf::magnetics {

// B (T) at `point` (m, relative to the cuboid's centre, in the magnet's frame) of a cuboid with half side lengths
// `half_size` (m) and polarisation `polarization_t` (T, J = mu0 M; any direction). Outside the magnet this is the
// free-space field; inside it includes J (B = mu0 H + J). On the straight line that extends an edge beyond the
// magnet it is the field's limit there. On an edge or corner itself, where the field is singular, the singular
// logarithm is dropped (finite, not meaningful there).
Eigen::Vector3d cuboid_field(const Eigen::Vector3d& half_size, const Eigen::Vector3d& polarization_t,
                             const Eigen::Vector3d& point);

// The field of a z-polarised cuboid with polarisation 1 T: the kernel the other directions are rotated onto.
Eigen::Vector3d cuboid_field_z(const Eigen::Vector3d& half_size, const Eigen::Vector3d& point);

}  // namespace mf::magnetics
