// One full controller cycle on the MagFloor (768 coils, 8 sections): derivative, PIDs, coil selection, Gamma from
// the harmonic model, the pseudo-inverse and the re-allocation with three saturated coils (issue 7: <= 20 us).
#include <benchmark/benchmark.h>

#include "common/config/loader.hpp"
#include "common/control/from_config.hpp"

namespace {

struct Fixture {
  mf::config::Installation inst = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) +
                                                                     "/deploy/config/magfloor-camera.textproto");
  mf::magnetics::HarmonicModel model = mf::magnetics::HarmonicModel::load(mf::magnetics::default_harmonic_model_path());
  mf::stator::CoilMap map = mf::stator::CoilMap::from_config(inst.stator());
  mf::control::Controller c;
  mf::control::ControllerInputs in;
  std::vector<int> sections;
  // Every section reports active each cycle, as the amplifiers' feedback does (a silent one shuts the mover off).
  void report_sections() {
    for (int id : sections) c.set_section_report(id, mf::control::SectionReport::kActive);
  }

  explicit Fixture(bool estimator) {
    auto s = mf::control::controller_settings(inst);
    s.estimator_enabled = estimator;
    c.configure(s, &model, &map);
    for (const auto& sec : inst.stator().sections()) sections.push_back(static_cast<int>(sec.id()));
    in.pose_valid = in.reference_valid = true;
    in.reference << 0.21, -0.13, 0.006, 0.001, -0.001, 0.3;
    in.pose = in.reference;
    in.pose[2] += map.height_at(0.21, -0.13);  // on its reference: no error, no integrator growth
    c.update(in);
    c.enable_drives();
    c.enable_control();
  }
  // A z feed-forward that saturates exactly `n` coils at this pose.
  bool saturate(int n) {
    for (double f = 0; f < 2000; f += 0.5) {
      in.feedforward[2] = f;
      ++in.frame;
      report_sections();
      if (c.update(in).allocation.saturated == n) return true;
    }
    return false;
  }
};

void run(benchmark::State& state, bool estimator, int saturated) {
  Fixture fx(estimator);
  if (!fx.saturate(saturated)) {
    state.SkipWithError("no feed-forward saturates that many coils");
    return;
  }
  int seen = 0;
  for (auto _ : state) {
    ++fx.in.frame;
    fx.report_sections();
    const auto& out = fx.c.update(fx.in);
    seen = out.allocation.saturated;
    benchmark::DoNotOptimize(out.allocation.current_a.data());
  }
  state.counters["saturated"] = seen;
  state.counters["active_coils"] = fx.c.output().active.count;
  if (fx.c.output().state != mf::control::ControllerState::kActive) state.SkipWithError("the controller shut off");
}

void BM_ControllerCycleMagFloor(benchmark::State& state) { run(state, false, 0); }
void BM_ControllerCycleMagFloorThreeSaturated(benchmark::State& state) { run(state, false, 3); }
void BM_ControllerCycleMagFloorEstimatorThreeSaturated(benchmark::State& state) { run(state, true, 3); }
BENCHMARK(BM_ControllerCycleMagFloor)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControllerCycleMagFloorThreeSaturated)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ControllerCycleMagFloorEstimatorThreeSaturated)->Unit(benchmark::kMicrosecond);

}  // namespace
