#pragma once
// The real-time force and torque model of a coil under the mover (thesis §2.4, after Xu et al. [26]), fitted to
// the ground-truth integration by common/magnetics/harmonic_fit. Per ampere, in mover coordinates, for a coil at
// (cx, cy, cz) aligned with the mover (relative yaw is not modelled: its error is reported by the fit).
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
#include <array>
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
};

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
};

class HarmonicModel {
 public:
  explicit HarmonicModel(const HarmonicCoefficients& c) : c_(c) {}
  // Throws std::runtime_error naming the file and the problem.
  static HarmonicModel load(const std::filesystem::path& file);
  void save(const std::filesystem::path& file) const;
  std::string to_json_text() const;

  // Wrench per ampere on the mover for a coil whose winding top centre is at (cx, cy, cz) in mover coordinates.
  Wrench wrench(double cx_m, double cy_m, double cz_m) const;
  const HarmonicCoefficients& coefficients() const { return c_; }

 private:
  HarmonicCoefficients c_;
};

// The committed coefficients: deploy/magnetics/harmonic_model.json in the source tree.
std::filesystem::path default_harmonic_model_path();

}  // namespace mf::magnetics
