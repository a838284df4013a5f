#pragma once
// The controller core on the MagFloor, levitating on its reference at (0.21, -0.13) m with every section reporting
// active each cycle, as the amplifiers' feedback does (a silent one would shut the mover off): the set-up of the
// controller benchmark and of the latency benchmark's relay. Needs MAGFLOOR_SOURCE_ROOT.
#include <string>
#include <vector>

#include "common/config/loader.hpp"
#include "common/control/from_config.hpp"

namespace mf::bench {

struct LevitatingController {
  mf::config::Installation inst = mf::config::load_installation_file(std::string(MAGFLOOR_SOURCE_ROOT) +
                                                                     "/deploy/config/magfloor-camera.textproto");
  mf::magnetics::HarmonicModel model = mf::magnetics::HarmonicModel::load(mf::magnetics::default_harmonic_model_path());
  mf::stator::CoilMap map = mf::stator::CoilMap::from_config(inst.stator());
  mf::control::Controller c;
  mf::control::ControllerInputs in;
  std::vector<int> sections;

  explicit LevitatingController(bool estimator) {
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

  // One controller cycle on a new frame.
  const mf::control::ControllerOutputs& cycle() {
    ++in.frame;
    for (int id : sections) c.set_section_report(id, mf::control::SectionReport::kActive);
    return c.update(in);
  }
};

}  // namespace mf::bench
