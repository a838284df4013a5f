// The per-cycle cost of the real-time cores: an amplifier's fieldbus cycle for a MagFloor section (96 coils, 48
// drives: the section controller plus the simulated drives at 10 kHz inside the 0.5 ms cycle), and one planner step.
#include <benchmark/benchmark.h>

#include <vector>

#include "common/drive/section_controller.hpp"
#include "common/drive/sim_backend.hpp"
#include "common/planner/planner.hpp"

namespace {

void BM_AmplifierCycle96Coils(benchmark::State& state) {
  mf::drive::SimBackendParams bp;
  bp.drives = 48;
  mf::drive::SimSectionBackend backend(bp);
  mf::drive::SectionController section;
  mf::drive::SectionConfig c;
  c.coil_count = 96;
  section.configure(c);
  std::vector<mf::drive::DriveFeedback> fb(48);
  std::vector<float> targets(96, 1.5f);
  int64_t now = 1'000'000'000;
  uint64_t k = 0;
  for (auto _ : state) {
    mf::drive::SectionInputs in;
    in.now_ns = now += 500'000;
    in.new_targets = true;
    in.target_a = targets.data();
    in.target_enable = true;
    in.target_cycle = ++k;
    in.request_drives_on = k == 1;
    const auto& out = section.update(in, fb.data());
    backend.cycle(out.commands.data(), fb.data());
    benchmark::DoNotOptimize(fb.data());
  }
}
BENCHMARK(BM_AmplifierCycle96Coils)->Unit(benchmark::kMicrosecond);

void BM_PlannerStepOnAnXyRamp(benchmark::State& state) {
  mf::planner::Planner p;
  p.configure({});
  mf::planner::Vector6 start;
  start << -0.1, -0.1, 0.006, 0, 0, 0;
  mf::planner::Vector6 goal = start;
  goal[0] = goal[1] = 0.1;
  mf::planner::PlannerInputs in;
  int n = 0;
  for (auto _ : state) {
    if (n++ % 3000 == 0) {
      p.reset(start);
      p.goal(goal, {true, true, false, false, false, false});
    }
    benchmark::DoNotOptimize(p.update(in).position.data());
  }
}
BENCHMARK(BM_PlannerStepOnAnXyRamp)->Unit(benchmark::kNanosecond);

}  // namespace
