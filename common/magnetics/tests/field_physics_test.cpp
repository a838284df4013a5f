// What physics demands of the magnetic-nodes field and the Halbach layout.
#include <gtest/gtest.h>

#include <cmath>

#include "common/magnetics/cuboid_field.hpp"
#include "common/magnetics/field_map.hpp"
#include "common/magnetics/magnet_array.hpp"

namespace mf::magnetics {
namespace {

using V = Eigen::Vector3d;

template <class F>
Eigen::Matrix3d jacobian(const F& field, const V& p, double h) {
  Eigen::Matrix3d j;
  for (int k = 0; k < 3; ++k) {
    V d = V::Zero();
    d[k] = h;
    j.col(k) = (field(p + d) - field(p - d)) / (2 * h);  // j(i, k) = dB_i / dx_k
  }
  return j;
}

TEST(FieldPhysics, CuboidFieldHasNoDivergenceOrCurlOutside) {
  const V half(0.0127, 0.0127, 0.005), j(0.3, -0.5, 1.2);
  auto f = [&](const V& p) { return cuboid_field(half, j, p); };
  for (const V& p : {V(0.02, 0.01, -0.011), V(-0.03, 0.004, 0.02), V(0.005, -0.016, -0.0062)}) {
    const Eigen::Matrix3d d = jacobian(f, p, 1e-6);
    const double scale = d.norm();
    EXPECT_LT(std::abs(d.trace()) / scale, 1e-5) << p.transpose();
    const V curl(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1));
    EXPECT_LT(curl.norm() / scale, 1e-5) << p.transpose();
  }
}

TEST(FieldPhysics, FarFieldOfOneMagnetIsADipole) {
  const V half(0.0127, 0.0127, 0.005), j(0, 0, 1.4);
  const double volume = 8 * half.prod();
  for (const V& dir : {V(0, 0, 1), V(1, 0, 0), V(1, 1, 1).normalized()}) {
    const V p = 2.0 * dir;  // 2 m away: 100 times the magnet's size
    // B = mu0/(4 pi r^3) (3 (m.r) r - m) with mu0 m = J V.
    const V mu0m = j * volume;
    const V dipole = (3 * mu0m.dot(dir) * dir - mu0m) / (4 * M_PI * std::pow(p.norm(), 3));
    EXPECT_LT((cuboid_field(half, j, p) - dipole).norm() / dipole.norm(), 1e-3) << dir.transpose();
  }
}

TEST(FieldPhysics, InsideTheMagnetBIncludesThePolarisation) {
  // Just outside and just inside the north face: Bz is continuous across it (normal B), so it equals J/2 there.
  const V half(0.01, 0.01, 0.01);
  const double out = cuboid_field(half, {0, 0, 1}, {0, 0, 0.0100001}).z();
  const double in = cuboid_field(half, {0, 0, 1}, {0, 0, 0.0099999}).z();
  EXPECT_NEAR(out, in, 1e-4);
  EXPECT_GT(out, 0.3);
}

class HalbachArray : public ::testing::Test {
 protected:
  HalbachSpec spec;
  MagnetArray array = MagnetArray::halbach(spec);
};

TEST_F(HalbachArray, Has36PolesAnd84HorizontalMagnets) {
  int poles = 0, horizontal = 0, up = 0;
  for (const auto& m : array.magnets()) {
    if (m.polarization_t.z() != 0) {
      ++poles;
      up += m.polarization_t.z() > 0;
    } else {
      ++horizontal;
    }
  }
  EXPECT_EQ(poles, 36);
  EXPECT_EQ(up, 18);
  EXPECT_EQ(horizontal, 84);
  EXPECT_NEAR(array.pole_pitch_m(), 0.0508, 1e-12);
  EXPECT_NEAR(2 * array.half_extent_m(), 0.3302, 1e-9);
  // With its aluminium frame the magnets must fit the 6.6 kg mover (§3.1).
  EXPECT_GT(array.magnet_mass_kg(7500), 5.0);
  EXPECT_LT(array.magnet_mass_kg(7500), 6.4);
}

TEST_F(HalbachArray, StrongSideFacesTheCoils) {
  // Mean |B|^2 over one period in the centre, 6 mm below the array and 6 mm above it.
  const double tau = array.pole_pitch_m();
  double below = 0, above = 0;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) {
      const double x = (i + 0.5) / 16 * 2 * tau, y = (j + 0.5) / 16 * 2 * tau;
      below += array.field({x, y, -0.006}).squaredNorm();
      above += array.field({x, y, spec.magnet_height_m + 0.006}).squaredNorm();
    }
  EXPECT_GT(below, 4 * above);
}

TEST_F(HalbachArray, BzUnderTheCentreAlternatesWithPeriodTwoTau) {
  const double tau = array.pole_pitch_m();
  for (double x = -0.03; x <= 0.03; x += 0.005) {
    const double b0 = array.field({x, 0.0254, -0.006}).z();
    const double b1 = array.field({x + tau, 0.0254, -0.006}).z();
    const double b2 = array.field({x + 2 * tau, 0.0254, -0.006}).z();
    EXPECT_NEAR(b1, -b0, 0.02 * 0.32 * spec.remanence_t) << x;  // within 2 % of the peak: the centre is nearly periodic
    EXPECT_NEAR(b2, b0, 0.02 * 0.32 * spec.remanence_t) << x;
  }
  // Peak under a pole at a 6 mm gap: a quarter of the remanence (0.35 T for N50 magnets).
  EXPECT_GT(std::abs(array.field({0.0254, 0.0254, -0.006}).z()), 0.25 * spec.remanence_t);
}

TEST_F(HalbachArray, MirrorSymmetries) {
  for (const V& p : {V(0.031, 0.052, -0.004), V(0.14, -0.02, -0.02), V(-0.08, 0.17, -0.007)}) {
    const V b = array.field(p);
    const V bmx = array.field({-p.x(), p.y(), p.z()});
    const V bmy = array.field({p.x(), -p.y(), p.z()});
    // Mirroring x inverts the pole pattern: Bz and By change sign, Bx does not.
    EXPECT_NEAR(bmx.z(), -b.z(), 1e-9);
    EXPECT_NEAR(bmx.x(), b.x(), 1e-9);
    EXPECT_NEAR(bmx.y(), -b.y(), 1e-9);
    EXPECT_NEAR(bmy.z(), -b.z(), 1e-9);
    EXPECT_NEAR(bmy.y(), b.y(), 1e-9);
    EXPECT_NEAR(bmy.x(), -b.x(), 1e-9);
  }
}

// The FieldMap's nodes lie at offsets from each magnet that put many exactly on the lines that extend the magnets'
// vertical edges: there too the map holds the array's field (up to its float storage).
TEST_F(HalbachArray, FieldMapNodesHoldTheArraysField) {
  FieldMapSpec map_spec;
  map_spec.half_width_m = 0.02;
  map_spec.z_levels_m = {-0.004, -0.001};  // below the array (its underside is z = 0)
  const FieldMap map(array, spec, map_spec);
  const double h = map.spacing_m();
  const int n = static_cast<int>(std::ceil(map_spec.half_width_m / h));
  double worst_t = 0;
  for (double z : map_spec.z_levels_m) {
    for (int iy = -n; iy <= n; ++iy) {
      for (int ix = -n; ix <= n; ++ix) {
        const V p(ix * h, iy * h, z), off(1e-9, 1e-9, 0);
        // The array's field there as its limit from points just off the node, which lie on no edge's line.
        const V limit = 2 * array.field(p + off) - array.field(p + 2 * off);
        worst_t = std::max(worst_t, (map.field(p) - limit).norm());
      }
    }
  }
  EXPECT_LT(worst_t, 1e-5);  // T; the field there is some 0.2-0.6 T
}

TEST_F(HalbachArray, ArrayFieldHasNoDivergenceOrCurlBelow) {
  auto f = [&](const V& p) { return array.field(p); };
  for (const V& p : {V(0.01, 0.02, -0.003), V(0.15, 0.12, -0.01), V(-0.2, 0.0, -0.005)}) {
    const Eigen::Matrix3d d = jacobian(f, p, 1e-6);
    EXPECT_LT(std::abs(d.trace()) / d.norm(), 1e-5);
    const V curl(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1));
    EXPECT_LT(curl.norm() / d.norm(), 1e-5);
  }
}

}  // namespace
}  // namespace mf::magnetics
