// One plant step of the MagFloor with one mover over 36 energised coils (issue 4): the ground-truth wrench of 36
// coils from the table, eddy drag, contact and a Runge-Kutta step. The real-time factor at 10 kHz is
// 1e-4 s / (time per step).
#include <benchmark/benchmark.h>

#include "common/config/loader.hpp"
#include "common/plant/from_config.hpp"

namespace {

void BM_PlantStepMagFloor36Coils(benchmark::State& state) {
  const auto inst = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) +
                                                       "/deploy/config/magfloor-camera.textproto");
  const auto models = mf::plant::load_plant_models(inst);
  auto plant = mf::plant::make_plant(inst, *models, 1);
  mf::plant::Vector6 pose;
  pose << 0.3, 0.2, plant->parts().surface.coil_top_at(0.3, 0.2) + 0.006, 0, 0, 0.2;
  plant->place(pose);
  int energised = 0;
  for (int k = 0; k < plant->coil_count(); ++k) {
    const auto& c = plant->parts().true_coil_positions[k];
    if (std::abs(c.x() - 0.3) < 0.2032 && std::abs(c.y() - 0.2) < 0.2032 && energised < 36) {
      plant->set_coil_current(k, 1.0 + 0.01 * k);
      ++energised;
    }
  }
  for (auto _ : state) {
    plant->step();
    plant->place(pose);  // keep it over the same coils; placing costs a few ns
    benchmark::DoNotOptimize(plant->truth().pose.data());
  }
  state.counters["energised"] = energised;
  state.counters["realtime_factor_10kHz"] =
      benchmark::Counter(1e-4 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlantStepMagFloor36Coils)->Unit(benchmark::kMicrosecond);

}  // namespace

namespace {

void BM_PlantParts(benchmark::State& state) {
  const auto inst = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) +
                                                       "/deploy/config/magfloor-camera.textproto");
  const auto models = mf::plant::load_plant_models(inst);
  auto plant = mf::plant::make_plant(inst, *models, 1);
  mf::plant::Vector6 pose;
  pose << 0.3, 0.2, plant->parts().surface.coil_top_at(0.3, 0.2) + 0.006, 0, 0, 0.2;
  plant->place(pose);
  int energised = 0;
  for (int k = 0; k < plant->coil_count(); ++k) {
    const auto& c = plant->parts().true_coil_positions[k];
    if (state.range(0) && std::abs(c.x() - 0.3) < 0.2032 && std::abs(c.y() - 0.2) < 0.2032 && energised < 36) {
      plant->set_coil_current(k, 1.0 + 0.01 * k);
      ++energised;
    }
  }
  plant->step();
  for (auto _ : state) {
    if (state.range(1) == 0) {
      benchmark::DoNotOptimize(plant->magnetic_wrench_in_mover());
    } else {
      plant->step();
      plant->body().state() = plant->body().state();
    }
  }
}
BENCHMARK(BM_PlantParts)->Args({1, 0})->Args({0, 1})->Unit(benchmark::kMicrosecond);

}  // namespace
