// The in-process harness (issue 11): one controller period (1 ms) of the whole loop levitating, per installation,
// and its real-time factor: the plant's ten steps, the sensor models and codecs, fusion, planner, controller and
// every section's fieldbus cycles.
#include <benchmark/benchmark.h>

#include "common/config/loader.hpp"
#include "common/harness/closed_loop.hpp"

namespace {

const char* kInstallations[] = {"prototype64-camera", "prototype64-laser", "magfloor-camera"};

void BM_HarnessMillisecond(benchmark::State& state) {
  const auto inst = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) + "/deploy/config/" +
                                                       kInstallations[state.range(0)] + ".textproto");
  static const auto model = mf::magnetics::HarmonicModel::load(mf::magnetics::default_harmonic_model_path());
  mf::harness::ClosedLoopOptions o;
  o.run_self_test = false;
  mf::harness::ClosedLoop loop(inst, mf::plant::load_plant_models(inst), model, o);
  if (const auto why = loop.start_up(); !why.empty()) {
    state.SkipWithError(why.c_str());
    return;
  }
  loop.set_recording(false);
  for (auto _ : state) loop.step();
  state.SetLabel(kInstallations[state.range(0)]);
  state.counters["realtime_factor"] =
      benchmark::Counter(1e-3 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HarnessMillisecond)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

}  // namespace
