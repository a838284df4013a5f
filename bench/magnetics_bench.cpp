// The magnetics on the 1 kHz path (Gamma for 36 coils from the harmonic model, thesis §2.4: 90 us on the
// thesis's industrial PC) and on the plant's (the ground-truth table), beside direct integration of the same coils.
#include <benchmark/benchmark.h>

#include <chrono>

#include "common/config/loader.hpp"
#include "common/magnetics/from_config.hpp"
#include "common/magnetics/wrench_matrix.hpp"

namespace mm = mf::magnetics;

namespace {

struct Scene {
  mm::MoverPoseInGlobal pose;
  mm::CoilSet coils;
  mm::MagneticsModelSpec spec;
};

// 36 coils of the MagFloor grid around a mover a little off centre, tilted and turned.
Scene scene() {
  Scene s;
  const auto inst = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) +
                                                       "/deploy/config/magfloor-camera.textproto");
  s.spec = mm::magnetics_spec(inst);
  s.pose.position_m = {0.021, -0.013, 0.006};
  s.pose.alpha_rad = 0.001;
  s.pose.beta_rad = -0.0015;
  s.pose.gamma_rad = 0.2;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      s.coils.position_in_global.col(s.coils.count++) = Eigen::Vector3d((i - 2.5) * 0.0762, (j - 2.5) * 0.0762, 0);
  return s;
}

double direct_seconds(const Scene& s) {
  const auto array = mm::MagnetArray::halbach(s.spec.magnets);
  const auto mesh = mm::mesh_coil(s.spec.winding, s.spec.mesh);
  const auto t0 = std::chrono::steady_clock::now();
  double sink = 0;
  for (int i = 0; i < s.coils.count; ++i) {
    const Eigen::Vector3d c = s.coils.position_in_global.col(i) - s.pose.position_m;
    sink += mm::integrate_coil_wrench(mesh, array, {c.x(), c.y(), c.z(), -s.pose.gamma_rad},
                                      {0, 0, s.spec.center_of_mass_z_m})[2];
  }
  benchmark::DoNotOptimize(sink);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_HarmonicGamma36Coils(benchmark::State& state) {
  const Scene s = scene();
  const mm::HarmonicModel model = mm::HarmonicModel::load(mm::default_harmonic_model_path());
  mm::WrenchMatrix gamma;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    mm::harmonic_wrench_matrix(model, s.pose, s.coils, gamma);
    benchmark::DoNotOptimize(gamma.data());
  }
  const double per_iter = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
                          static_cast<double>(state.iterations());
  const double direct = direct_seconds(s);
  state.counters["direct_36_coils_s"] = direct;
  state.counters["speed_ratio_vs_direct"] = direct / per_iter;
}
BENCHMARK(BM_HarmonicGamma36Coils)->Unit(benchmark::kMicrosecond);

void BM_TableGamma36Coils(benchmark::State& state) {
  const Scene s = scene();
  mm::WrenchTable table;
  try {
    table = mm::WrenchTable::load(mm::default_table_path(s.spec.fingerprint()), s.spec.fingerprint());
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  mm::WrenchMatrix gamma;
  for (auto _ : state) {
    mm::table_wrench_matrix(table, s.pose, s.coils, gamma);
    benchmark::DoNotOptimize(gamma.data());
  }
}
BENCHMARK(BM_TableGamma36Coils)->Unit(benchmark::kMicrosecond);

}  // namespace
