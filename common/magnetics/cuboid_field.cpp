#include "common/magnetics/cuboid_field.hpp"

#include <cmath>

namespace mf::magnetics {
namespace {

constexpr double kInv4Pi = 0.25 / M_PI;

// ln(y + R) for R = sqrt(x^2 + y^2 + z^2), without cancellation when y < 0: there y + R = (x^2 + z^2) / (R - y).
// On the line x = z = 0 beyond the node (y < 0) ln(x^2 + z^2) is singular, but eq. 2.4 takes these terms in pairs of
// nodes that share x and z (the two ends of one edge) with opposite signs, so the singular part cancels and the pair
// keeps ln(|y2| / |y1|): the term returned there is its finite part, -ln(R - y). That is the field's limit on the
// straight line that extends an edge beyond the magnet (the FieldMap's grid puts nodes exactly on such lines).
double log_y_plus_r(double x, double y, double z, double r) {
  if (y >= 0) return std::log(y + r);
  const double num = x * x + z * z;
  if (num <= 0) return -std::log(r - y);
  return std::log(num / (r - y));
}

}  // namespace

Eigen::Vector3d cuboid_field_z(const Eigen::Vector3d& half, const Eigen::Vector3d& p) {
  // eq. 2.4 summed over the eight nodes (eq. 2.5). Node k sits at corner (sx*a, sy*b, sz*c); its charge sign is
  // that of the face it belongs to (+ on the north face z = +c) times the alternation over x and y corners.
  double bx = 0, by = 0, bz = 0;
  for (int ix = 0; ix < 2; ++ix) {
    const double xr = p.x() - (ix ? half.x() : -half.x());
    for (int iy = 0; iy < 2; ++iy) {
      const double yr = p.y() - (iy ? half.y() : -half.y());
      for (int iz = 0; iz < 2; ++iz) {
        const double zr = p.z() - (iz ? half.z() : -half.z());
        const double sign = ((ix + iy + iz) % 2 == 0) ? -1.0 : 1.0;  // (-1)^(ix+iy+iz+1)
        const double r = std::sqrt(xr * xr + yr * yr + zr * zr);
        bx -= sign * log_y_plus_r(xr, yr, zr, r);   // eq. 2.4a, as ln(y + R) with the opposite sign
        by -= sign * log_y_plus_r(yr, xr, zr, r);   // eq. 2.4b
        if (zr != 0 && r > 0) bz += sign * std::atan(xr * yr / (zr * r));  // eq. 2.4c
      }
    }
  }
  Eigen::Vector3d b(bx * kInv4Pi, by * kInv4Pi, bz * kInv4Pi);
  // atan's branch: inside the magnet's z-slab the field gains the polarisation itself.
  if (std::abs(p.x()) < half.x() && std::abs(p.y()) < half.y() && std::abs(p.z()) < half.z()) b.z() += 1.0;
  return b;
}

Eigen::Vector3d cuboid_field(const Eigen::Vector3d& half, const Eigen::Vector3d& j, const Eigen::Vector3d& p) {
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  if (j.z() != 0) b += j.z() * cuboid_field_z(half, p);
  if (j.x() != 0) {
    // Rotate x onto z by the cyclic permutation (x, y, z) -> (y, z, x): a proper rotation.
    const Eigen::Vector3d bp = cuboid_field_z({half.y(), half.z(), half.x()}, {p.y(), p.z(), p.x()});
    b += j.x() * Eigen::Vector3d(bp.z(), bp.x(), bp.y());
  }
  if (j.y() != 0) {
    // (x, y, z) -> (z, x, y) puts y on z.
    const Eigen::Vector3d bp = cuboid_field_z({half.z(), half.x(), half.y()}, {p.z(), p.x(), p.y()});
    b += j.y() * Eigen::Vector3d(bp.y(), bp.z(), bp.x());
  }
  return b;
}

}  // namespace mf::magnetics
