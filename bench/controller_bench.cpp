// One full controller cycle on the MagFloor (768 coils, 8 sections): derivative, PIDs, coil selection, Gamma from
// the harmonic model, the pseudo-inverse and the re-allocation with three saturated coils (issue 7: <= 20 us).
#include <benchmark/benchmark.h>

#include "bench/levitating_controller.hpp"

namespace {

// A z feed-forward that saturates exactly `n` coils at the fixture's pose.
bool saturate(mf::bench::LevitatingController& fx, int n) {
  for (double f = 0; f < 2000; f += 0.5) {
    fx.in.feedforward[2] = f;
    if (fx.cycle().allocation.saturated == n) return true;
  }
  return false;
}

void run(benchmark::State& state, bool estimator, int saturated) {
  mf::bench::LevitatingController fx(estimator);
  if (!saturate(fx, saturated)) {
    state.SkipWithError("no feed-forward saturates that many coils");
    return;
  }
  int seen = 0;
  for (auto _ : state) {
    const auto& out = fx.cycle();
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
