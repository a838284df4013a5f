#pragma once
// The real-time force and torque model of a coil under the mover (thesis §2.4, after Xu et al. [26]), fitted to
// the ground-truth integration by common/magnetics/harmonic_fit. Per ampere, in mover coordinates, for a coil at
// (cx, cy, cz) turned by a relative yaw psi against the mover.
//
// Nine regions by the coil centre: the centre (|cx|, |cy| <= U0), four edges and four corners.
//  - Centre, eq. 2.8: Fx = Kx cos(ex) sin(ey), Fy = Ky sin(ex) cos(ey), Fz = Kz sin(ex) sin(ey), e = pi c / tau,
//    K(cz) = k0 exp(k1 cz + k2 cz^2): decaying exponentially below the array.
//  - Edges: the harmonic across the edge is replaced by a modified third-order Fourier series in the distance u
//    from the centre line, f(u, cz) = a0 + sum_n a_n cos(n w (u - U0)) + b_n sin(n w (u - U0)), whose amplitudes
//    and frequency w change with cz (each a quadratic in cz). By the array's symmetries (mirror in x, in y, and
//    the swap of x and y) three functions f1, f2, f3 serve every edge: on an edge of constant y,
//    Fx = Kx cos(ex) f1(|cy|) sgn(cy), Fy = Ky sin(ex) f2(|cy|), Fz = Kz sin(ex) f3(|cy|) sgn(cy);
//    the edges of constant x follow by the swap.
//  - Corners: superposition of the two edges' profiles: Fx = Kx f2(|cx|) f1(|cy|) sgn(cy), and so on.
//  - Between regions the model is made continuous: over the first 6 mm of an edge region the centre's profile
//    blends into the edge's (smoothstep), so a coil on a boundary does not flip the model from one fit to the other.
//  - Torque, eq. 2.9, with effective torque arms fitted to the data: rx = cx + dx, ry = cy + dy,
//    rz1 and rz2 = cz - z_com + d(cz); on edges and corners four more series t1..t4 add the torque that the arms
//    cannot (t1 to Tx, t2 to Ty, t3 to Tz on an edge of constant y; t4 to Tz in a corner, paired with f2
//    so that Tz changes sign under the swap of x and y as the data does).
//  - Relative yaw (beyond the thesis; issue 23). Each force harmonic of the array is the gradient of the flux it
//    links through the coil, and a turn of the coil changes that flux by the coil's form factor along the
//    harmonic's wave vector, the same for Fx, Fy and Fz of it. The square coil is unchanged by a quarter turn and by
//    a mirror, so the factor is an even function of 4 psi: the aligned model's forces are scaled by gains
//    g(psi, cz) = 1 + sum_{n=1,2} a_n(cz) (cos(4 n psi) - 1). In the centre one g serves Fx and Fy and one Fz.
//    Where the coil overhangs the array's edge its turn changes the overhang too, so the profile across an edge
//    changes shape, not only size: on an edge each force profile f_k becomes
//    f_k(u, cz) + (cos 4 psi - 1) h4_k(u, cz) + (cos 8 psi - 1) h8_k(u, cz), the h on f_k's own Fourier basis (the
//    same phase, so no more trigonometry). The corners have gains of their own. All blended by the region weights
//    above; the torques built from the forces follow them.
//    The flux's change with psi is a torque about the coil's own axis: in the centre
//    Tz += Fz_aligned * sum_{n=1,2} e_n(cz) sin(4 n psi) (e_n in metres: about g'(psi) over the decay rate); on an
//    edge a series of its own on f3's basis times sin(4 psi) and sin(8 psi) (odd in psi, as the torque is under the
//    array's mirrors). The coil's own torque about the horizontal axes changes too, in the centre:
//    Tx += (cos 4 psi - 1) p(cz) Fy_aligned + sin 4 psi q(cz) Fx_aligned, Ty += -(cos 4 psi - 1) p(cz) Fx_aligned +
//    sin 4 psi q(cz) Fy_aligned (p, q in metres; what eq. 2.9's effective arms cannot follow).
#include <array>
#include <cmath>
#include <filesystem>
#include <string>

#include "common/magnetics/wrench.hpp"

namespace mf::magnetics {

// A quantity that changes with cz: p0 + p1 cz + p2 cz^2.
struct Quadratic {
  double p0 = 0, p1 = 0, p2 = 0;
  double operator()(double cz) const { return p0 + (p1 + p2 * cz) * cz; }
};

// f(u, cz) = a0 + sum_{n=1..3} a_n cos(n w (u - u0)) + b_n sin(n w (u - u0)); zero for u beyond u_end.
struct EdgeSeries {
  Quadratic w;                 // rad/m
  std::array<Quadratic, 7> c;  // a0, a1, b1, a2, b2, a3, b3
  double operator()(double u, double cz, double u0, double u_end) const;
  // The series' seven basis values at u (1, then cos and sin of 1, 2, 3 times the phase); zero beyond u_end.
  void basis(double u, double cz, double u0, double u_end, double out[7]) const;
  double combine(const double basis[7], double cz) const;
};

// The relative-yaw terms (see above): each gain is a_1, a_2; torque_z is e_1, e_2 (m).
using YawGain = std::array<Quadratic, 2>;
struct RelativeYaw;
// The yaw terms of one edge profile on that profile's basis: h4 times m4 plus h8 times m8, where (m4, m8) are
// (cos 4 psi - 1, cos 8 psi - 1) for a force and (sin 4 psi, sin 8 psi) for the torque about the coil's axis.
struct EdgeYawSeries {
  std::array<Quadratic, 7> c4, c8;
  double combine(const double basis[7], double cz, double m4, double m8) const;
};
struct YawTerms {
  YawGain center_xy, center_z;       // Fx and Fy; Fz
  YawGain corner_xy, corner_z;
  std::array<EdgeYawSeries, 3> edge;  // of f1, f2, f3
  YawGain torque_z;
  Quadratic torque_xy_cos, torque_xy_sin;  // p and q (m)
  EdgeYawSeries edge_torque_z;        // on f3's basis (N m/A per unit of the aligned lift's amplitude)
};

// cos and sin of 4 psi and 8 psi for one relative yaw psi: the same for every coil under a mover whose tilt is
// neglected, so Gamma takes them once.
struct RelativeYaw {
  double c4 = 1, s4 = 0, c8 = 1, s8 = 0;
  static RelativeYaw of(double yaw_rad);
};

// A yaw gain's value: 1 + a_1(cz) (cos 4 psi - 1) + a_2(cz) (cos 8 psi - 1).
inline double yaw_gain(const YawGain& a, double cz, const RelativeYaw& yaw) {
  return 1.0 + a[0](cz) * (yaw.c4 - 1.0) + a[1](cz) * (yaw.c8 - 1.0);
}

struct HarmonicCoefficients {
  double pole_pitch_m = 0.0508;     // tau
  double center_half_width_m = 0;   // U0: the centre region ends here
  double edge_end_m = 0;            // beyond this the model gives no force (the coil is off the array)
  double center_of_mass_z_m = 0;    // torque reference point
  uint64_t fingerprint = 0;         // of the magnet and coil parameters the fit was made for
  Quadratic kx, ky, kz;             // ln K: K = exp(q(cz)) * sign
  double kx_sign = 1, ky_sign = 1, kz_sign = 1;
  // Effective torque arms (eq. 2.9): offsets from the geometric arm.
  double dx1 = 0, dy1 = 0, dx2 = 0, dy2 = 0;
  Quadratic dz1, dz2;
  EdgeSeries f1, f2, f3;            // forces on edges
  EdgeSeries t1, t2, t3, t4;        // torques on edges and corners
  YawTerms yaw;                     // zero: the thesis's aligned model

  // eq. 2.8's centre amplitudes K(cz) (N/A): exp(q(cz)) with their signs.
  struct Amplitudes {
    double kx, ky, kz;
  };
  Amplitudes amplitudes(double cz) const {
    return {kx_sign * std::exp(kx(cz)), ky_sign * std::exp(ky(cz)), kz_sign * std::exp(kz(cz))};
  }
  // The same coefficients without the yaw terms: §2.4's model as the thesis has it.
  HarmonicCoefficients aligned() const {
    HarmonicCoefficients a = *this;
    a.yaw = {};
    return a;
  }
};

class HarmonicModel {
 public:
  explicit HarmonicModel(const HarmonicCoefficients& c) : c_(c) {}
  // Throws std::runtime_error naming the file and the problem.
  static HarmonicModel load(const std::filesystem::path& file);
  void save(const std::filesystem::path& file) const;
  std::string to_json_text() const;

  // Wrench per ampere on the mover for a coil whose winding top centre is at (cx, cy, cz) in mover coordinates,
  // turned by `yaw` against the mover (as CoilInMover::yaw_rad).
  Wrench wrench(double cx_m, double cy_m, double cz_m, const RelativeYaw& yaw) const;
  Wrench wrench(double cx_m, double cy_m, double cz_m, double relative_yaw_rad) const {
    return wrench(cx_m, cy_m, cz_m, RelativeYaw::of(relative_yaw_rad));
  }
  const HarmonicCoefficients& coefficients() const { return c_; }

 private:
  HarmonicCoefficients c_;
};

// The committed coefficients: deploy/magnetics/harmonic_model.json in the source tree.
std::filesystem::path default_harmonic_model_path();

}  // namespace mf::magnetics
