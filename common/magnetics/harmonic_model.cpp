#include "common/magnetics/harmonic_model.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#ifndef MAGFLOOR_SOURCE_ROOT
#define MAGFLOOR_SOURCE_ROOT "."
#endif

namespace mf::magnetics {
namespace {

// cos and sin in single precision: the controller evaluates them for every active coil every cycle, where they
// were half of Gamma's time, and their 1e-7 is far below the model's own error (a per cent of the peak). The
// series' cos and sin of 2 and 3 times a phase then follow by the angle-sum identities.
void sincos_single(double angle_rad, double& c, double& s) {
  const float a = static_cast<float>(angle_rad);
  c = std::cos(a);
  s = std::sin(a);
}

}  // namespace

void EdgeSeries::basis(double u, double cz, double u0, double u_end, double out[7]) const {
  if (u > u_end) {
    for (int m = 0; m < 7; ++m) out[m] = 0.0;
    return;
  }
  double c1 = 0, s1 = 0;
  sincos_single(w(cz) * (u - u0), c1, s1);
  const double c2 = c1 * c1 - s1 * s1, s2 = 2 * s1 * c1;
  out[0] = 1.0;
  out[1] = c1;
  out[2] = s1;
  out[3] = c2;
  out[4] = s2;
  out[5] = c2 * c1 - s2 * s1;
  out[6] = s2 * c1 + c2 * s1;
}

double EdgeSeries::combine(const double b[7], double cz) const {
  double v = 0;
  for (int m = 0; m < 7; ++m) v += c[m](cz) * b[m];
  return v;
}

double EdgeSeries::operator()(double u, double cz, double u0, double u_end) const {
  double b[7];
  basis(u, cz, u0, u_end, b);
  return combine(b, cz);
}

double EdgeYawSeries::combine(const double b[7], double cz, double m4, double m8) const {
  double v4 = 0, v8 = 0;
  for (int m = 0; m < 7; ++m) {
    v4 += c4[m](cz) * b[m];
    v8 += c8[m](cz) * b[m];
  }
  return m4 * v4 + m8 * v8;
}

namespace {

constexpr double kBlendM = 0.006;

// 0 up to U0, smoothstep to 1 at U0 + kBlendM.
double edge_weight(double u, double u0) {
  if (u <= u0) return 0.0;
  if (u >= u0 + kBlendM) return 1.0;
  const double t = (u - u0) / kBlendM;
  return t * t * (3 - 2 * t);
}

// The edge profiles f1..f3 across one axis in an edge region (weight b > 0): aligned, and with the edge's yaw terms
// by yaw_weight; and the edge's torque about the coil's axis, per unit of the lift's amplitude along the edge.
struct EdgeProfiles {
  double aligned[3] = {0, 0, 0}, turned[3] = {0, 0, 0};
  double own_torque = 0;
};

EdgeProfiles edge_profiles(const HarmonicCoefficients& c, double u, double b, double yaw_weight, double cz,
                           const RelativeYaw& yaw) {
  EdgeProfiles p;
  if (b <= 0) return p;
  const EdgeSeries* f[3] = {&c.f1, &c.f2, &c.f3};
  for (int k = 0; k < 3; ++k) {
    double basis[7];
    f[k]->basis(u, cz, c.center_half_width_m, c.edge_end_m, basis);
    p.aligned[k] = p.turned[k] = f[k]->combine(basis, cz);
    if (yaw_weight <= 0) continue;
    p.turned[k] += yaw_weight * c.yaw.edge[k].combine(basis, cz, yaw.c4 - 1.0, yaw.c8 - 1.0);
    if (k == 2) p.own_torque = yaw_weight * c.yaw.edge_torque_z.combine(basis, cz, yaw.s4, yaw.s8);
  }
  return p;
}

}  // namespace

RelativeYaw RelativeYaw::of(double yaw_rad) {
  RelativeYaw y;
  y.c4 = std::cos(4 * yaw_rad);
  y.s4 = std::sin(4 * yaw_rad);
  y.c8 = y.c4 * y.c4 - y.s4 * y.s4;
  y.s8 = 2 * y.s4 * y.c4;
  return y;
}

Wrench HarmonicModel::wrench(double cx, double cy, double cz, const RelativeYaw& yaw) const {
  const double u0 = c_.center_half_width_m, u1 = c_.edge_end_m;
  const double ax = std::abs(cx), ay = std::abs(cy);
  if (ax > u1 || ay > u1) return Wrench::Zero();
  const double sx = cx < 0 ? -1.0 : 1.0, sy = cy < 0 ? -1.0 : 1.0;
  double cex = 0, sex = 0, cey = 0, sey = 0;
  sincos_single(M_PI * cx / c_.pole_pitch_m, cex, sex);
  sincos_single(M_PI * cy / c_.pole_pitch_m, cey, sey);
  const auto [kx, ky, kz] = c_.amplitudes(cz);
  // Region weights: 0 in the centre, rising smoothly to 1 over the first kBlendM of an edge region. The regions'
  // fits do not meet exactly at U0, and a coil sitting on the boundary (the prototype's do, at every position
  // symmetric to the grid) would otherwise flip the model between them at every micrometre of motion.
  const double bx = edge_weight(ax, u0), by = edge_weight(ay, u0);
  auto mix = [](double centre, double edge, double b) { return centre + b * (edge - centre); };
  const YawTerms& y = c_.yaw;
  // The edges' yaw terms fade out towards a corner (1 - the other axis's weight), where the corner's gains take over.
  const EdgeProfiles px = edge_profiles(c_, ax, bx, 1 - by, cz, yaw), py = edge_profiles(c_, ay, by, 1 - bx, cz, yaw);
  // Profiles along x and along y of each force component (eq. 2.8 in the centre, f1..f3 beyond U0).
  const double fx_x = mix(cex, px.turned[1], bx);
  const double fx_y = mix(sey, sy * py.turned[0], by);
  const double fy_x = mix(sex, sx * px.turned[0], bx);
  const double fy_y = mix(cey, py.turned[1], by);
  const double fz_x = mix(sex, sx * px.turned[2], bx);
  const double fz_y = mix(sey, sy * py.turned[2], by);
  // The centre's and the corners' yaw gains (the edges' yaw is in their profiles), weighted as the regions are.
  const double w_center = (1 - bx) * (1 - by), w_corner = bx * by, w_edge = 1 - w_center - w_corner;
  const double g_xy = w_center * yaw_gain(y.center_xy, cz, yaw) + w_edge + w_corner * yaw_gain(y.corner_xy, cz, yaw);
  const double g_z = w_center * yaw_gain(y.center_z, cz, yaw) + w_edge + w_corner * yaw_gain(y.corner_z, cz, yaw);
  // The torque about the coil's axis is against the lift before any yaw term.
  const double fz_aligned = kz * mix(sex, sx * px.aligned[2], bx) * mix(sey, sy * py.aligned[2], by);
  const double fx_aligned = kx * mix(cex, px.aligned[1], bx) * mix(sey, sy * py.aligned[0], by);
  const double fy_aligned = ky * mix(sex, sx * px.aligned[0], bx) * mix(cey, py.aligned[1], by);
  const double fx = g_xy * kx * fx_x * fx_y, fy = g_xy * ky * fy_x * fy_y, fz = g_z * kz * fz_x * fz_y;

  // eq. 2.9 with the effective arms.
  const double zr = cz - c_.center_of_mass_z_m;
  const double rx1 = cx + sx * c_.dx1, ry1 = cy + sy * c_.dy1, rx2 = cx + sx * c_.dx2, ry2 = cy + sy * c_.dy2;
  const double rz1 = zr + c_.dz1(cz), rz2 = zr + c_.dz2(cz);
  double tx = ry1 * fz - rz1 * fy;
  double ty = -rx1 * fz + rz2 * fx;
  double tz = rx2 * fy - ry2 * fx;
  // Edge and corner torque series (t1..t3 on an edge of constant y; the swap gives the edge of constant x),
  // weighted like the regions they belong to; they belong to the lift (t1, t2) and to the horizontal forces (t3,
  // t4), and are scaled by their gains.
  if (const double w = by * (1 - bx); w > 0) {
    tx += g_z * w * sex * c_.t1(ay, cz, u0, u1);
    ty += g_z * w * cex * sy * c_.t2(ay, cz, u0, u1);
    tz += g_xy * w * cex * c_.t3(ay, cz, u0, u1);
  }
  if (const double w = bx * (1 - by); w > 0) {
    // Swap x and y: T' = -(Ty, Tx, Tz) of the mirrored coil.
    ty -= g_z * w * sey * c_.t1(ax, cz, u0, u1);
    tx -= g_z * w * cey * sx * c_.t2(ax, cz, u0, u1);
    tz -= g_xy * w * cey * c_.t3(ax, cz, u0, u1);
  }
  if (const double w = bx * by; w > 0) {
    // Tz is even in x and in y and changes sign under the swap: the antisymmetric pairing of t4 with f2.
    tz += g_xy * w * (c_.t4(ax, cz, u0, u1) * py.aligned[1] - px.aligned[1] * c_.t4(ay, cz, u0, u1));
  }
  // The coil's own torque about the horizontal axes as it turns: fitted in the centre, and there only (on the edges
  // and corners it made the fit worse).
  const double p_arm = w_center * (yaw.c4 - 1.0) * y.torque_xy_cos(cz), q_arm = w_center * yaw.s4 * y.torque_xy_sin(cz);
  tx += p_arm * fy_aligned + q_arm * fx_aligned;
  ty += -p_arm * fx_aligned + q_arm * fy_aligned;
  // The linked flux's change with the coil's yaw: a torque about its axis.
  tz += fz_aligned * (y.torque_z[0](cz) * yaw.s4 + y.torque_z[1](cz) * yaw.s8);
  // On an edge the series of its own, by the edge's weight (the swap of x and y keeps its sign: odd in psi).
  tz += kz * (by * (1 - bx) * sex * sy * py.own_torque + bx * (1 - by) * sey * sx * px.own_torque);
  Wrench w;
  w << fx, fy, fz, tx, ty, tz;
  return w;
}

namespace {

// Twelve significant digits: far beyond the fit's accuracy, and the same text from the same table on any machine
// even where the last bits of a libm function differ.
double rounded(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return std::strtod(buf, nullptr);
}

nlohmann::json to_json(const Quadratic& q) { return nlohmann::json::array({rounded(q.p0), rounded(q.p1), rounded(q.p2)}); }
Quadratic quadratic_from(const nlohmann::json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

nlohmann::json to_json(const EdgeSeries& s) {
  nlohmann::json c = nlohmann::json::array();
  for (const auto& q : s.c) c.push_back(to_json(q));
  return {{"w_rad_per_m", to_json(s.w)}, {"coefficients", c}};
}
nlohmann::json to_json(const YawGain& a) { return nlohmann::json::array({to_json(a[0]), to_json(a[1])}); }
YawGain pair_from(const nlohmann::json& j) {
  if (j.size() != 2) throw std::runtime_error("a yaw term needs 2 harmonics");
  return {quadratic_from(j.at(0)), quadratic_from(j.at(1))};
}

EdgeYawSeries edge_yaw_series_from(const nlohmann::json& j) {
  EdgeYawSeries e;
  for (const char* key : {"h4", "h8"}) {
    const auto& h = j.at(key);
    if (h.size() != 7) throw std::runtime_error("an edge profile's yaw term needs 7 coefficients");
    for (size_t m = 0; m < 7; ++m) (key[1] == '4' ? e.c4 : e.c8)[m] = quadratic_from(h.at(m));
  }
  return e;
}

EdgeSeries series_from(const nlohmann::json& j) {
  EdgeSeries s;
  s.w = quadratic_from(j.at("w_rad_per_m"));
  const auto& c = j.at("coefficients");
  if (c.size() != s.c.size()) throw std::runtime_error("an edge series needs 7 coefficients");
  for (size_t i = 0; i < s.c.size(); ++i) s.c[i] = quadratic_from(c.at(i));
  return s;
}

}  // namespace

std::string HarmonicModel::to_json_text() const {
  nlohmann::json j;
  j["model"] = "MagFloor harmonic coil model (thesis section 2.4, with relative yaw); fitted by ./magfloor magnetics";
  char fp[24];
  std::snprintf(fp, sizeof fp, "%016llx", static_cast<unsigned long long>(c_.fingerprint));
  j["fingerprint"] = fp;
  j["pole_pitch_m"] = rounded(c_.pole_pitch_m);
  j["center_half_width_m"] = rounded(c_.center_half_width_m);
  j["edge_end_m"] = rounded(c_.edge_end_m);
  j["center_of_mass_z_m"] = rounded(c_.center_of_mass_z_m);
  j["ln_kx"] = to_json(c_.kx);
  j["ln_ky"] = to_json(c_.ky);
  j["ln_kz"] = to_json(c_.kz);
  j["k_signs"] = {c_.kx_sign, c_.ky_sign, c_.kz_sign};
  j["arm_offsets_m"] = {{"dx1", rounded(c_.dx1)}, {"dy1", rounded(c_.dy1)}, {"dx2", rounded(c_.dx2)}, {"dy2", rounded(c_.dy2)},
                        {"dz1", to_json(c_.dz1)}, {"dz2", to_json(c_.dz2)}};
  j["f1"] = to_json(c_.f1);
  j["f2"] = to_json(c_.f2);
  j["f3"] = to_json(c_.f3);
  j["t1"] = to_json(c_.t1);
  j["t2"] = to_json(c_.t2);
  j["t3"] = to_json(c_.t3);
  j["t4"] = to_json(c_.t4);
  const YawTerms& y = c_.yaw;
  auto series = [](const EdgeYawSeries& e) {
    nlohmann::json h4 = nlohmann::json::array(), h8 = nlohmann::json::array();
    for (int m = 0; m < 7; ++m) {
      h4.push_back(to_json(e.c4[m]));
      h8.push_back(to_json(e.c8[m]));
    }
    return nlohmann::json{{"h4", h4}, {"h8", h8}};
  };
  nlohmann::json edges = nlohmann::json::array();
  for (const auto& e : y.edge) edges.push_back(series(e));
  j["relative_yaw"] = {{"center_xy_gain", to_json(y.center_xy)}, {"center_z_gain", to_json(y.center_z)},
                       {"corner_xy_gain", to_json(y.corner_xy)}, {"corner_z_gain", to_json(y.corner_z)},
                       {"edge_f1_f2_f3", edges},                 {"torque_z_arm_m", to_json(y.torque_z)},
                       {"edge_torque_z", series(y.edge_torque_z)},
                       {"torque_xy_arms_m", {to_json(y.torque_xy_cos), to_json(y.torque_xy_sin)}}};
  return j.dump(1) + "\n";
}

void HarmonicModel::save(const std::filesystem::path& file) const {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << to_json_text();
}

HarmonicModel HarmonicModel::load(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": harmonic model coefficients not found");
  try {
    const auto j = nlohmann::json::parse(in);
    HarmonicCoefficients c;
    c.fingerprint = std::stoull(j.at("fingerprint").get<std::string>(), nullptr, 16);
    c.pole_pitch_m = j.at("pole_pitch_m");
    c.center_half_width_m = j.at("center_half_width_m");
    c.edge_end_m = j.at("edge_end_m");
    c.center_of_mass_z_m = j.at("center_of_mass_z_m");
    c.kx = quadratic_from(j.at("ln_kx"));
    c.ky = quadratic_from(j.at("ln_ky"));
    c.kz = quadratic_from(j.at("ln_kz"));
    c.kx_sign = j.at("k_signs").at(0);
    c.ky_sign = j.at("k_signs").at(1);
    c.kz_sign = j.at("k_signs").at(2);
    const auto& a = j.at("arm_offsets_m");
    c.dx1 = a.at("dx1");
    c.dy1 = a.at("dy1");
    c.dx2 = a.at("dx2");
    c.dy2 = a.at("dy2");
    c.dz1 = quadratic_from(a.at("dz1"));
    c.dz2 = quadratic_from(a.at("dz2"));
    c.f1 = series_from(j.at("f1"));
    c.f2 = series_from(j.at("f2"));
    c.f3 = series_from(j.at("f3"));
    c.t1 = series_from(j.at("t1"));
    c.t2 = series_from(j.at("t2"));
    c.t3 = series_from(j.at("t3"));
    c.t4 = series_from(j.at("t4"));
    const auto& y = j.at("relative_yaw");
    c.yaw.center_xy = pair_from(y.at("center_xy_gain"));
    c.yaw.center_z = pair_from(y.at("center_z_gain"));
    const auto& edges = y.at("edge_f1_f2_f3");
    if (edges.size() != 3) throw std::runtime_error("relative_yaw needs the yaw terms of 3 edge profiles");
    for (size_t k = 0; k < 3; ++k) c.yaw.edge[k] = edge_yaw_series_from(edges.at(k));
    c.yaw.edge_torque_z = edge_yaw_series_from(y.at("edge_torque_z"));
    c.yaw.torque_xy_cos = quadratic_from(y.at("torque_xy_arms_m").at(0));
    c.yaw.torque_xy_sin = quadratic_from(y.at("torque_xy_arms_m").at(1));
    c.yaw.corner_xy = pair_from(y.at("corner_xy_gain"));
    c.yaw.corner_z = pair_from(y.at("corner_z_gain"));
    c.yaw.torque_z = pair_from(y.at("torque_z_arm_m"));
    if (!(c.pole_pitch_m > 0) || !(c.edge_end_m > c.center_half_width_m))
      throw std::runtime_error("implausible region sizes");
    return HarmonicModel(c);
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

std::filesystem::path default_harmonic_model_path() {
  return std::filesystem::path(MAGFLOOR_SOURCE_ROOT) / "deploy" / "magnetics" / "harmonic_model.json";
}

}  // namespace mf::magnetics
