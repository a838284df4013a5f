#include "common/plant/from_config.hpp"

#include <random>
#include <stdexcept>

#include "common/geometry/box_inertia.hpp"
#include "common/magnetics/from_config.hpp"

namespace mf::plant {

std::shared_ptr<const PlantModels> load_plant_models(const mf::config::Installation& inst, int mover_index) {
  auto models = std::make_shared<PlantModels>();
  const auto spec = mf::magnetics::magnetics_spec(inst, mover_index);
  const uint64_t fp = spec.fingerprint();
  const auto table_file = mf::magnetics::default_table_path(fp);
  try {
    models->table = mf::magnetics::WrenchTable::load(table_file, fp);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string(e.what()) + " (make it with: ./magfloor magnetics)");
  }
  models->array = std::make_unique<mf::magnetics::MagnetArray>(mf::magnetics::MagnetArray::halbach(spec.magnets));
  const auto& st = inst.stator();
  char name[64];
  std::snprintf(name, sizeof name, "eddy_moments_%016llx.bin", static_cast<unsigned long long>(fp));
  models->damping = std::make_unique<EddyDamping>(*models->array, st.cover_sheet_conductivity_s_per_m(),
                                                  st.cover_sheet_thickness_m(), mf::magnetics::magnetics_cache_dir() / name);
  return models;
}

PlantSettings plant_settings(const mf::config::Installation& inst, int mover_index) {
  const auto& m = inst.movers(mover_index);
  PlantSettings s;
  s.step_s = 1.0 / inst.simulation().step_rate_hz();
  s.body.mass_kg = m.mass_kg();
  s.body.inertia_kg_m2 = mf::geometry::box_inertia(m.mass_kg(), m.size_x_m(), m.size_y_m(), m.size_z_m());
  s.body.com_in_mover_m = Eigen::Vector3d(0, 0, m.center_of_mass_z_m());
  s.size_x_m = m.size_x_m();
  s.size_y_m = m.size_y_m();
  s.bottom_sheet_m = m.bottom_sheet_thickness_m();
  s.contact.friction_coefficient = inst.simulation().friction_coefficient();
  s.eddy_damping_enabled = inst.simulation().eddy_damping();
  return s;
}

mf::stator::CoilMap true_coil_map(const mf::config::Installation& inst, uint64_t seed) {
  const auto nominal = mf::stator::CoilMap::from_config(inst.stator());
  const double tol = inst.stator().true_position_tolerance_m();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<mf::stator::Coil> coils = nominal.coils();
  for (auto& c : coils) {
    // Placement errors in x and y; heights are held better (the corners were measured, §4.4.2).
    c.center_in_global_m.x() += tol * n(rng);
    c.center_in_global_m.y() += tol * n(rng);
    c.center_in_global_m.z() += 0.5 * tol * n(rng);
  }
  return mf::stator::CoilMap::from_coils(std::move(coils));
}

PlantParts plant_parts(const mf::config::Installation& inst, const PlantModels& models, uint64_t seed) {
  PlantParts parts;
  parts.table = &models.table;
  parts.damping = models.damping.get();
  const auto map = true_coil_map(inst, seed);
  for (const auto& c : map.coils()) {
    parts.true_coil_positions.push_back(c.center_in_global_m);
    parts.section_ids.push_back(c.section_id);
    parts.coil_index.push_back(c.index);
  }
  parts.surface = StatorSurface(map, inst.stator().bobbin_gap_m(), inst.stator().cover_sheet_thickness_m());
  return parts;
}

std::unique_ptr<Plant> make_plant(const mf::config::Installation& inst, const PlantModels& models, uint64_t seed,
                                  int mover_index) {
  auto plant = std::make_unique<Plant>(plant_settings(inst, mover_index), plant_parts(inst, models, seed));
  const auto& m = inst.movers(mover_index);
  plant->place_resting(m.start_x_m(), m.start_y_m(), m.start_yaw_rad());
  return plant;
}

CameraModelSettings camera_model_settings(const mf::config::Installation& inst) {
  const auto& c = inst.sensors().camera();
  CameraModelSettings s;
  s.frame_rate_hz = c.frame_rate_hz();
  s.processing_delay_s = c.processing_delay_s();
  s.period_jitter = c.period_jitter();
  s.late_frame_probability = c.late_frame_probability();
  s.late_frame_fraction = c.late_frame_fraction();
  s.occlusion_probability = c.occlusion_probability();
  s.capture_phase_s = c.capture_phase_s();
  s.clock_error_ppm = c.clock_error_ppm();
  const auto& n = c.noise();
  s.noise_sigma << n.x_m(), n.y_m(), n.z_m(), n.alpha_rad(), n.beta_rad(), n.gamma_rad();
  s.seed = inst.simulation().seed() * 7919 + 1;
  return s;
}

LaserModelSettings laser_model_settings(const mf::config::Installation& inst) {
  LaserModelSettings s;
  s.frame_rate_hz = inst.sensors().laser().frame_rate_hz();
  s.delay_s = inst.sensors().laser().processing_delay_s();
  s.seed = inst.simulation().seed() * 104729 + 3;
  return s;
}

}  // namespace mf::plant
