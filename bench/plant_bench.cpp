// One plant step of the MagFloor with one mover over 36 energised coils (issue 4): the ground-truth wrench of 36
// coils from the table, eddy drag, contact and a Runge-Kutta step. The real-time factor at 10 kHz is
// 1e-4 s / (time per step). BM_PlantParts splits it: the table wrench alone, and a step with no coil energised.
#include <benchmark/benchmark.h>

#include "common/config/loader.hpp"
#include "common/plant/from_config.hpp"

namespace {

// The MagFloor plant with its mover levitating at (0.3, 0.2) m, yaw 0.2 rad; the coils under it (at most 36)
// energised when `energise`.
struct MagFloorPlant {
  mf::config::Installation inst = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) +
                                                                     "/deploy/config/magfloor-camera.textproto");
  std::shared_ptr<const mf::plant::PlantModels> models = mf::plant::load_plant_models(inst);
  std::unique_ptr<mf::plant::Plant> plant = mf::plant::make_plant(inst, *models, 1);
  mf::plant::Vector6 pose;
  int energised = 0;

  explicit MagFloorPlant(bool energise) {
    pose << 0.3, 0.2, plant->parts().surface.coil_top_at(0.3, 0.2) + 0.006, 0, 0, 0.2;
    plant->place(pose);
    for (int k = 0; k < plant->coil_count() && energise; ++k) {
      const auto& c = plant->parts().true_coil_positions[k];
      if (std::abs(c.x() - 0.3) < 0.2032 && std::abs(c.y() - 0.2) < 0.2032 && energised < 36) {
        plant->set_coil_current(k, 1.0 + 0.01 * k);
        ++energised;
      }
    }
  }
};

// Arg: the mover's speed along x in mm/s. As in the closed loop, the coils' currents change every fifth step (the
// fieldbus's 2 kHz); the plant looks the wrench up again then, and whenever the mover has moved 2 um since the
// last lookup: at 0 mm/s that is 2 kHz, at 1000 mm/s every step.
void BM_PlantStepMagFloor36Coils(benchmark::State& state) {
  MagFloorPlant fx(true);
  const double dx_per_step_m = static_cast<double>(state.range(0)) * 1e-3 * 1e-4;
  mf::plant::Vector6 pose = fx.pose;
  int step = 0;
  for (auto _ : state) {
    if (++step % 5 == 0) fx.plant->set_coil_current(0, 1.0 + 1e-3 * (step % 10));
    fx.plant->step();
    pose[0] = fx.pose[0] + dx_per_step_m * (step % 1000);  // over the same coils, 0.1 s of travel at most
    fx.plant->place(pose);
    benchmark::DoNotOptimize(fx.plant->truth().pose.data());
  }
  state.counters["energised"] = fx.energised;
  state.counters["realtime_factor_10kHz"] =
      benchmark::Counter(1e-4 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlantStepMagFloor36Coils)->Arg(0)->Arg(1000)->Unit(benchmark::kMicrosecond);

// Arg 0: the table wrench of the energised coils alone. Arg 1: a whole step with no coil energised.
void BM_PlantParts(benchmark::State& state) {
  const bool step_only = state.range(0) == 1;
  MagFloorPlant fx(!step_only);
  fx.plant->step();
  for (auto _ : state) {
    if (step_only) fx.plant->step();
    else benchmark::DoNotOptimize(fx.plant->magnetic_wrench_in_mover());
  }
}
BENCHMARK(BM_PlantParts)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
