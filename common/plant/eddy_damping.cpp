#include "common/plant/eddy_damping.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <thread>

namespace mf::plant {
namespace {

constexpr uint32_t kCacheMagic = 0x4d464544;  // "MFED"

// Integrals over the plane z = -depth below the array, on a grid fine against the 25.4 mm cells, out to where the
// field has died away. The array is symmetric in x and in y: one quadrant, mirrored.
SheetMoments integrate_plane(const mf::magnetics::MagnetArray& array, double depth) {
  const double half = array.half_extent_m() + 0.08, step = array.pole_pitch_m() / 2 / 8;
  const int n = static_cast<int>(std::ceil(half / step));
  SheetMoments m;
  for (int j = 0; j < n; ++j) {
    const double y = (j + 0.5) * step;
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * step;
      const double bz = array.field(Eigen::Vector3d(x, y, -depth)).z();
      const double b2 = bz * bz * step * step * 4;  // four mirrored cells
      m.bz2 += b2;
      m.bz2_xx += b2 * x * x;
      m.bz2_yy += b2 * y * y;
    }
  }
  return m;
}

}  // namespace

EddyDamping::EddyDamping(const mf::magnetics::MagnetArray& array, double sigma, double d,
                         const std::filesystem::path& cache_file)
    : sigma_d_(sigma * d) {
  // The cache key: the field at a few points says whether the array is the same one.
  const double probe = array.field(Eigen::Vector3d(0.011, 0.023, -0.003)).z() + array.field(Eigen::Vector3d(0.1, -0.05, -0.006)).x();
  if (!cache_file.empty()) {
    std::ifstream in(cache_file, std::ios::binary);
    uint32_t magic = 0;
    int count = 0;
    double stored_probe = 0;
    if (in.read(reinterpret_cast<char*>(&magic), sizeof magic) && magic == kCacheMagic &&
        in.read(reinterpret_cast<char*>(&count), sizeof count) && count == kDepths &&
        in.read(reinterpret_cast<char*>(&stored_probe), sizeof stored_probe) && stored_probe == probe) {
      table_.resize(kDepths);
      if (in.read(reinterpret_cast<char*>(table_.data()), sizeof(SheetMoments) * kDepths)) return;
    }
    table_.clear();
  }
  table_.resize(kDepths);
  const unsigned workers = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> threads;
  for (unsigned w = 0; w < workers; ++w)
    threads.emplace_back([&, w] {
      for (int k = static_cast<int>(w); k < kDepths; k += static_cast<int>(workers))
        table_[k] = integrate_plane(array, kFirstDepthM + k * kDepthStepM);
    });
  for (auto& t : threads) t.join();
  for (int k = 0; k < kDepths; ++k) {
    const int a = std::max(0, k - 1), b = std::min(kDepths - 1, k + 1);
    table_[k].decay_per_m = -std::log(table_[b].bz2 / table_[a].bz2) / ((b - a) * kDepthStepM);
  }
  if (!cache_file.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(cache_file.parent_path(), ec);
    std::ofstream out(cache_file, std::ios::binary | std::ios::trunc);
    const int count = kDepths;
    out.write(reinterpret_cast<const char*>(&kCacheMagic), sizeof kCacheMagic);
    out.write(reinterpret_cast<const char*>(&count), sizeof count);
    out.write(reinterpret_cast<const char*>(&probe), sizeof probe);
    out.write(reinterpret_cast<const char*>(table_.data()), sizeof(SheetMoments) * kDepths);
  }
}

SheetMoments EddyDamping::moments_at(double depth) const {
  if (table_.empty()) return {};
  const double f = std::clamp((depth - kFirstDepthM) / kDepthStepM, 0.0, kDepths - 1.0);
  const int k = std::min(static_cast<int>(f), kDepths - 2);
  const double t = f - k;
  const SheetMoments& a = table_[k];
  const SheetMoments& b = table_[k + 1];
  auto lerp_log = [t](double u, double v) { return u > 0 && v > 0 ? std::exp((1 - t) * std::log(u) + t * std::log(v)) : 0.0; };
  SheetMoments m;
  m.bz2 = lerp_log(a.bz2, b.bz2);
  m.bz2_xx = lerp_log(a.bz2_xx, b.bz2_xx);
  m.bz2_yy = lerp_log(a.bz2_yy, b.bz2_yy);
  m.decay_per_m = (1 - t) * a.decay_per_m + t * b.decay_per_m;
  return m;
}

EddyDamping::Drag EddyDamping::coefficients(double depth, double sx, double sy) const {
  const SheetMoments m = moments_at(depth);
  // Tilt: the depth under (x, y) is depth + sx x + sy y; with Bz^2 ~ exp(-k h) locally, the integral gains
  // k^2 / 2 (sx^2 Ixx + sy^2 Iyy) (the first-order term cancels by the array's symmetry).
  const double k = m.decay_per_m;
  const double bz2 = m.bz2 + 0.5 * k * k * (sx * sx * m.bz2_xx + sy * sy * m.bz2_yy);
  Drag d;
  d.cz = sigma_d_ * bz2;
  d.cx = d.cy = 0.5 * d.cz;
  d.c_roll = sigma_d_ * m.bz2_yy;   // vertical velocity y * omega_x
  d.c_pitch = sigma_d_ * m.bz2_xx;
  d.c_yaw = 0.5 * sigma_d_ * (m.bz2_xx + m.bz2_yy);  // horizontal velocity r * omega_z, split like c_x + c_y
  return d;
}

double EddyDamping::vertical_coefficient(double depth, double sx, double sy) const { return coefficients(depth, sx, sy).cz; }

}  // namespace mf::plant
