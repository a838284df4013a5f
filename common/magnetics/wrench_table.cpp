#include "common/magnetics/wrench_table.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/magnetics/field_map.hpp"

#ifndef MAGFLOOR_SOURCE_ROOT
#define MAGFLOOR_SOURCE_ROOT "."
#endif

namespace mf::magnetics {
namespace {

constexpr char kMagic[8] = {'M', 'F', 'W', 'T', 'A', 'B', '0', '1'};

uint64_t fnv1a(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// Catmull-Rom weights for a point at fraction t between samples 1 and 2 of four.
void catmull_rom(double t, double w[4]) {
  const double t2 = t * t, t3 = t2 * t;
  w[0] = 0.5 * (-t3 + 2 * t2 - t);
  w[1] = 0.5 * (3 * t3 - 5 * t2 + 2);
  w[2] = 0.5 * (-3 * t3 + 4 * t2 + t);
  w[3] = 0.5 * (t3 - t2);
}

}  // namespace

// The field computation's revision: a table (and the coefficients fitted to it) made by an earlier one is stale even
// for the same parameters. 2: the edge-line term of eq. 2.4 kept (cuboid_field.cpp, issue 23).
constexpr int kFieldRevision = 2;

uint64_t MagneticsModelSpec::fingerprint() const {
  std::ostringstream s;
  s.precision(17);
  s << "field " << kFieldRevision << " halbach " << magnets.cell_size_m << ' ' << magnets.cells_per_side << ' '
    << magnets.magnet_height_m << ' ' << magnets.remanence_t << " coil " << winding.outer_width_m << ' ' << winding.inner_width_m << ' '
    << winding.height_m << ' ' << winding.turns << " mesh " << mesh.across << ' ' << mesh.along << ' '
    << mesh.depth_per_interval << ' ' << mesh.depth_intervals << " com " << center_of_mass_z_m;
  return fnv1a(s.str());
}

double WrenchTable::yaw_at(int iyaw) const { return iyaw * (M_PI / 2) / spec_.yaw_count; }

WrenchTable WrenchTable::generate(const MagneticsModelSpec& model, const WrenchTableSpec& spec,
                                  const Progress& progress) {
  WrenchTable t;
  t.spec_ = spec;
  t.fingerprint_ = model.fingerprint();
  t.nxy_ = static_cast<int>(std::lround(2 * spec.half_range_xy_m / spec.step_xy_m)) + 1;
  t.data_.assign(static_cast<size_t>(t.nxy_) * t.nxy_ * spec.cz_count * spec.yaw_count * 6, 0.f);

  const MagnetArray array = MagnetArray::halbach(model.magnets);
  FieldMapSpec map_spec;
  // The rotated coil reaches half a diagonal beyond its centre; the winding reaches its height below cz.
  map_spec.half_width_m = spec.half_range_xy_m + model.winding.outer_width_m * 0.75;
  const double deepest = spec.cz_top_m - (spec.cz_count - 1) * spec.cz_step_m - model.winding.height_m;
  map_spec.z_levels_m = graded_levels(spec.cz_top_m + 1e-4, deepest - 1e-3, 0.00025, 1.08);
  const FieldMap map(array, model.magnets, map_spec);
  const auto mesh = mesh_coil(model.winding, model.mesh);
  const Eigen::Vector3d com(0, 0, model.center_of_mass_z_m);

  const int rows = spec.yaw_count * spec.cz_count * t.nxy_;  // one row = all ix for (iyaw, icz, iy)
  std::atomic<int> next{0}, done{0};
  auto worker = [&] {
    for (int row = next++; row < rows; row = next++) {
      const int iy = row % t.nxy_;
      const int icz = (row / t.nxy_) % spec.cz_count;
      const int iyaw = row / (t.nxy_ * spec.cz_count);
      for (int ix = 0; ix < t.nxy_; ++ix) {
        const CoilInMover coil{t.x_at(ix), t.x_at(iy), t.cz_at(icz), t.yaw_at(iyaw)};
        const Wrench w = integrate_coil_wrench(mesh, map, coil, com);
        float* out = &t.data_[t.offset(ix, iy, icz, iyaw)];
        for (int k = 0; k < 6; ++k) out[k] = static_cast<float>(w[k]);
      }
      const int d = ++done;
      if (progress && d % t.nxy_ == 0) progress(static_cast<double>(d) / rows);
    }
  };
  const unsigned n = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned i = 0; i < n; ++i) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  return t;
}

void WrenchTable::save(const std::filesystem::path& file) const {
  std::filesystem::create_directories(file.parent_path());
  const auto tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out.write(kMagic, sizeof kMagic);
    const int32_t ints[3] = {nxy_, spec_.cz_count, spec_.yaw_count};
    const double doubles[4] = {spec_.half_range_xy_m, spec_.step_xy_m, spec_.cz_top_m, spec_.cz_step_m};
    out.write(reinterpret_cast<const char*>(&fingerprint_), sizeof fingerprint_);
    out.write(reinterpret_cast<const char*>(ints), sizeof ints);
    out.write(reinterpret_cast<const char*>(doubles), sizeof doubles);
    out.write(reinterpret_cast<const char*>(data_.data()), static_cast<std::streamsize>(data_.size() * sizeof(float)));
    if (!out) throw std::runtime_error("could not write " + tmp);
  }
  std::filesystem::rename(tmp, file);  // readers never see a half-written table
}

WrenchTable WrenchTable::load(const std::filesystem::path& file, uint64_t expected) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": no ground-truth wrench table (run ./magfloor magnetics)");
  char magic[8];
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, kMagic, sizeof magic) != 0)
    throw std::runtime_error(file.string() + ": not a MagFloor wrench table (bad header)");
  WrenchTable t;
  int32_t ints[3];
  double doubles[4];
  in.read(reinterpret_cast<char*>(&t.fingerprint_), sizeof t.fingerprint_);
  in.read(reinterpret_cast<char*>(ints), sizeof ints);
  in.read(reinterpret_cast<char*>(doubles), sizeof doubles);
  if (!in) throw std::runtime_error(file.string() + ": truncated header");
  if (t.fingerprint_ != expected)
    throw std::runtime_error(file.string() + ": made for other magnet or coil parameters (run ./magfloor magnetics)");
  t.nxy_ = ints[0];
  t.spec_.cz_count = ints[1];
  t.spec_.yaw_count = ints[2];
  t.spec_.half_range_xy_m = doubles[0];
  t.spec_.step_xy_m = doubles[1];
  t.spec_.cz_top_m = doubles[2];
  t.spec_.cz_step_m = doubles[3];
  if (t.nxy_ < 4 || t.spec_.cz_count < 2 || t.spec_.yaw_count < 1 || t.nxy_ > 10000)
    throw std::runtime_error(file.string() + ": implausible dimensions");
  t.data_.resize(static_cast<size_t>(t.nxy_) * t.nxy_ * t.spec_.cz_count * t.spec_.yaw_count * 6);
  in.read(reinterpret_cast<char*>(t.data_.data()), static_cast<std::streamsize>(t.data_.size() * sizeof(float)));
  if (!in) throw std::runtime_error(file.string() + ": truncated data");
  return t;
}

Wrench WrenchTable::sample(int ix, int iy, int icz, int iyaw) const {
  const float* p = &data_[offset(ix, iy, icz, iyaw)];
  Wrench w;
  for (int k = 0; k < 6; ++k) w[k] = p[k];
  return w;
}

Wrench WrenchTable::lookup(const CoilInMover& coil) const {
  const double fx = (coil.cx_m + spec_.half_range_xy_m) / spec_.step_xy_m;
  const double fy = (coil.cy_m + spec_.half_range_xy_m) / spec_.step_xy_m;
  if (fx < 0 || fy < 0 || fx > nxy_ - 1 || fy > nxy_ - 1) return Wrench::Zero();
  const int ix = std::min(static_cast<int>(fx), nxy_ - 2);
  const int iy = std::min(static_cast<int>(fy), nxy_ - 2);
  double wx[4], wy[4];
  catmull_rom(fx - ix, wx);
  catmull_rom(fy - iy, wy);

  const double fz = std::clamp((spec_.cz_top_m - coil.cz_m) / spec_.cz_step_m, 0.0, spec_.cz_count - 1.0);
  const int iz = std::min(static_cast<int>(fz), spec_.cz_count - 2);
  const double tz = fz - iz;
  double yaw = std::fmod(coil.yaw_rad, M_PI / 2);
  if (yaw < 0) yaw += M_PI / 2;
  const double fyaw = yaw / (M_PI / 2) * spec_.yaw_count;
  const int ia = std::min(static_cast<int>(fyaw), spec_.yaw_count - 1);
  const double ta = fyaw - ia;
  const int ib = (ia + 1) % spec_.yaw_count;  // periodic over the quarter turn

  const bool interior = ix >= 1 && iy >= 1 && ix + 2 <= nxy_ - 1 && iy + 2 <= nxy_ - 1;
  if (interior) {
    // The usual case, and the plant's 10 kHz one: four samples of a row are 24 contiguous floats, so each row is
    // one 24-wide multiply-add against the x weights (vectorised), folded into the six components at the end.
    Eigen::Array<float, 24, 1> wrow;
    for (int i = 0; i < 4; ++i) wrow.segment<6>(6 * i).setConstant(static_cast<float>(wx[i]));
    Eigen::Array<float, 24, 1> acc24 = Eigen::Array<float, 24, 1>::Zero();
    for (int a = 0; a < 2; ++a) {
      const int iyaw = a ? ib : ia;
      const double wa = a ? ta : 1 - ta;
      for (int z = 0; z < 2; ++z) {
        const double wz = (z ? tz : 1 - tz) * wa;
        for (int j = 0; j < 4; ++j) {
          const float w = static_cast<float>(wz * wy[j]);
          acc24 += (w * wrow) * Eigen::Map<const Eigen::Array<float, 24, 1>>(&data_[offset(ix - 1, iy - 1 + j, iz + z, iyaw)]);
        }
      }
    }
    const Eigen::Array<float, 6, 1> acc = acc24.segment<6>(0) + acc24.segment<6>(6) + acc24.segment<6>(12) + acc24.segment<6>(18);
    return acc.matrix().cast<double>();
  }
  Eigen::Matrix<float, 6, 1> acc = Eigen::Matrix<float, 6, 1>::Zero();
  for (int a = 0; a < 2; ++a) {
    const int iyaw = a ? ib : ia;
    const double wa = a ? ta : 1 - ta;
    for (int z = 0; z < 2; ++z) {
      const double wz = (z ? tz : 1 - tz) * wa;
      for (int j = 0; j < 4; ++j) {
        const int yy = std::clamp(iy - 1 + j, 0, nxy_ - 1);
        for (int i = 0; i < 4; ++i) {
          const int xx = std::clamp(ix - 1 + i, 0, nxy_ - 1);
          const float w = static_cast<float>(wz * wy[j] * wx[i]);
          acc += w * Eigen::Map<const Eigen::Matrix<float, 6, 1>>(&data_[offset(xx, yy, iz + z, iyaw)]);
        }
      }
    }
  }
  return acc.cast<double>();
}

std::filesystem::path magnetics_cache_dir() {
  if (const char* env = std::getenv("MAGFLOOR_CACHE_DIR"); env && *env) return env;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "magfloor";
  if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache" / "magfloor";
  return std::filesystem::path(MAGFLOOR_SOURCE_ROOT) / ".cache";
}

std::filesystem::path default_table_path(uint64_t fingerprint) {
  char name[64];
  std::snprintf(name, sizeof name, "wrench_table_%016llx.bin", static_cast<unsigned long long>(fingerprint));
  return magnetics_cache_dir() / name;
}

}  // namespace mf::magnetics
