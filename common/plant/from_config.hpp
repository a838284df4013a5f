#pragma once
// A plant for an installation's mover: its mass and box inertia (§3.1), the true coil positions (the map the
// controller uses, moved by a seeded random error of stator.true_position_tolerance_m, §4.4.2), the cover sheet,
// the wrench table from the magnetics cache and the eddy-current integrals.
#include <memory>

#include "common/config/magfloor_config.pb.h"
#include "common/magnetics/magnet_array.hpp"
#include "common/plant/camera_model.hpp"
#include "common/plant/laser_model.hpp"
#include "common/plant/plant.hpp"
#include "common/stator/coil_map.hpp"

namespace mf::plant {

// What a plant needs that is costly to build: loaded once, shared by every plant (and test) of the process.
struct PlantModels {
  mf::magnetics::WrenchTable table;
  std::unique_ptr<mf::magnetics::MagnetArray> array;
  std::unique_ptr<EddyDamping> damping;
};

// Throws std::runtime_error naming what is missing (e.g. the table: run ./magfloor magnetics).
std::shared_ptr<const PlantModels> load_plant_models(const mf::config::Installation& inst, int mover_index = 0);

PlantSettings plant_settings(const mf::config::Installation& inst, int mover_index = 0);
// The stator as it truly is: the installation's map with each coil moved by the seeded tolerance.
mf::stator::CoilMap true_coil_map(const mf::config::Installation& inst, uint64_t seed);
PlantParts plant_parts(const mf::config::Installation& inst, const PlantModels& models, uint64_t seed);

// The camera system (§5.1, Table 5.3) and the laser rig's timing (§5.2), seeded from simulation.seed.
CameraModelSettings camera_model_settings(const mf::config::Installation& inst);
LaserModelSettings laser_model_settings(const mf::config::Installation& inst);

std::unique_ptr<Plant> make_plant(const mf::config::Installation& inst, const PlantModels& models, uint64_t seed,
                                  int mover_index = 0);

}  // namespace mf::plant
