#pragma once
#include "common/config/loader.hpp"
#include "common/magnetics/harmonic_model.hpp"
#include "common/stator/coil_map.hpp"

namespace mf::control::testing {

inline mf::config::Installation installation(const std::string& name) {
  return mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) + "/deploy/config/" + name + ".textproto");
}

inline const mf::magnetics::HarmonicModel& harmonic_model() {
  static const auto model = mf::magnetics::HarmonicModel::load(mf::magnetics::default_harmonic_model_path());
  return model;
}

}  // namespace mf::control::testing
