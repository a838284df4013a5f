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

double EdgeSeries::operator()(double u, double cz, double u0, double u_end) const {
  if (u > u_end) return 0.0;
  const double phase = w(cz) * (u - u0);
  // cos and sin of 2 and 3 times the phase by the angle-sum identities: one sincos for the three harmonics (the
  // controller evaluates this for most active coils every cycle, and the trigonometry was half its time).
  const double c1 = std::cos(phase), s1 = std::sin(phase);
  const double c2 = c1 * c1 - s1 * s1, s2 = 2 * s1 * c1;
  const double c3 = c2 * c1 - s2 * s1, s3 = s2 * c1 + c2 * s1;
  return c[0](cz) + c[1](cz) * c1 + c[2](cz) * s1 + c[3](cz) * c2 + c[4](cz) * s2 + c[5](cz) * c3 + c[6](cz) * s3;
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

}  // namespace

Wrench HarmonicModel::wrench(double cx, double cy, double cz) const {
  const double u0 = c_.center_half_width_m, u1 = c_.edge_end_m;
  const double ax = std::abs(cx), ay = std::abs(cy);
  if (ax > u1 || ay > u1) return Wrench::Zero();
  const double sx = cx < 0 ? -1.0 : 1.0, sy = cy < 0 ? -1.0 : 1.0;
  const double ex = M_PI * cx / c_.pole_pitch_m, ey = M_PI * cy / c_.pole_pitch_m;
  const double kx = c_.kx_sign * std::exp(c_.kx(cz)), ky = c_.ky_sign * std::exp(c_.ky(cz)),
               kz = c_.kz_sign * std::exp(c_.kz(cz));
  // Region weights: 0 in the centre, rising smoothly to 1 over the first kBlendM of an edge region. The regions'
  // fits do not meet exactly at U0, and a coil sitting on the boundary (the prototype's do, at every position
  // symmetric to the grid) would otherwise flip the model between them at every micrometre of motion.
  const double bx = edge_weight(ax, u0), by = edge_weight(ay, u0);
  auto mix = [](double centre, double edge, double b) { return centre + b * (edge - centre); };
  // Profiles along x and along y of each force component (eq. 2.8 in the centre, f1..f3 beyond U0).
  const double fx_x = mix(std::cos(ex), bx > 0 ? c_.f2(ax, cz, u0, u1) : 0.0, bx);
  const double fx_y = mix(std::sin(ey), by > 0 ? sy * c_.f1(ay, cz, u0, u1) : 0.0, by);
  const double fy_x = mix(std::sin(ex), bx > 0 ? sx * c_.f1(ax, cz, u0, u1) : 0.0, bx);
  const double fy_y = mix(std::cos(ey), by > 0 ? c_.f2(ay, cz, u0, u1) : 0.0, by);
  const double fz_x = mix(std::sin(ex), bx > 0 ? sx * c_.f3(ax, cz, u0, u1) : 0.0, bx);
  const double fz_y = mix(std::sin(ey), by > 0 ? sy * c_.f3(ay, cz, u0, u1) : 0.0, by);
  const double fx = kx * fx_x * fx_y, fy = ky * fy_x * fy_y, fz = kz * fz_x * fz_y;

  // eq. 2.9 with the effective arms.
  const double zr = cz - c_.center_of_mass_z_m;
  const double rx1 = cx + sx * c_.dx1, ry1 = cy + sy * c_.dy1, rx2 = cx + sx * c_.dx2, ry2 = cy + sy * c_.dy2;
  const double rz1 = zr + c_.dz1(cz), rz2 = zr + c_.dz2(cz);
  double tx = ry1 * fz - rz1 * fy;
  double ty = -rx1 * fz + rz2 * fx;
  double tz = rx2 * fy - ry2 * fx;
  // Edge and corner torque series (t1..t3 on an edge of constant y; the swap gives the edge of constant x),
  // weighted like the regions they belong to.
  if (const double w = by * (1 - bx); w > 0) {
    tx += w * std::sin(ex) * c_.t1(ay, cz, u0, u1);
    ty += w * std::cos(ex) * sy * c_.t2(ay, cz, u0, u1);
    tz += w * std::cos(ex) * c_.t3(ay, cz, u0, u1);
  }
  if (const double w = bx * (1 - by); w > 0) {
    // Swap x and y: T' = -(Ty, Tx, Tz) of the mirrored coil.
    ty -= w * std::sin(ey) * c_.t1(ax, cz, u0, u1);
    tx -= w * std::cos(ey) * sx * c_.t2(ax, cz, u0, u1);
    tz -= w * std::cos(ey) * c_.t3(ax, cz, u0, u1);
  }
  if (const double w = bx * by; w > 0) {
    // Tz is even in x and in y and changes sign under the swap: the antisymmetric pairing of t4 with f2.
    tz += w * (c_.t4(ax, cz, u0, u1) * c_.f2(ay, cz, u0, u1) - c_.f2(ax, cz, u0, u1) * c_.t4(ay, cz, u0, u1));
  }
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
  j["model"] = "MagFloor harmonic coil model (thesis section 2.4); fitted by ./magfloor magnetics";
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
