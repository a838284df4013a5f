#pragma once
// The magnetics parameters of an installation's mover and coils.
#include "common/config/magfloor_config.pb.h"
#include "common/magnetics/wrench_table.hpp"

namespace mf::magnetics {

inline MagneticsModelSpec magnetics_spec(const mf::config::Installation& inst, int mover_index = 0) {
  MagneticsModelSpec m;
  const auto& mover = inst.movers(mover_index);
  m.magnets.cell_size_m = mover.magnets().cell_size_m();
  m.magnets.cells_per_side = static_cast<int>(mover.magnets().cells_per_side());
  m.magnets.magnet_height_m = mover.magnets().magnet_height_m();
  m.magnets.remanence_t = mover.magnets().remanence_t();
  const auto& coil = inst.stator().coil();
  m.winding.outer_width_m = coil.outer_width_m();
  m.winding.inner_width_m = coil.inner_width_m();
  m.winding.height_m = coil.height_m();
  m.winding.turns = coil.turns();
  m.center_of_mass_z_m = mover.center_of_mass_z_m();
  return m;
}

}  // namespace mf::magnetics
