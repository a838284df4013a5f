#include "common/experiment/experiments.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "common/experiment/registry.hpp"

namespace mf::experiment {

namespace {

const char* kPrototypeCamera = "prototype64-camera";
const char* kPrototypeLaser = "prototype64-laser";
const char* kMagFloor = "magfloor-camera";

const std::map<std::string, void (*)(Lab&)>& functions() {
  static const std::map<std::string, void (*)(Lab&)> f = {
      {"precision", precision}, {"latency", latency},     {"step-x", step_x},     {"step-z", step_z},
      {"step-yaw", step_yaw},   {"square", square},       {"xramp", xramp},       {"rectangle", rectangle},
      {"yaw-spin", yaw_spin},   {"circle", circle},       {"figure-eight", figure_eight},
      {"max-speed", max_speed}, {"estimator", estimator}, {"ilc", ilc}};
  return f;
}

}  // namespace

const std::vector<ExperimentInfo>& experiment_list() {
  static const std::vector<ExperimentInfo> list = {
      {"precision", "small steps in every axis: sigma and 3 sigma of the error (§6.1, Table 6.1)",
       {kPrototypeLaser, kPrototypeCamera, kMagFloor}},
      {"latency", "1, 4 and 8 mm steps in x, latency by the §6.2 method", {kPrototypeLaser, kPrototypeCamera, kMagFloor}},
      {"step-x", "8 mm step in x: rise, settling, overshoot (§6.3)", {kPrototypeLaser, kPrototypeCamera, kMagFloor}},
      {"step-z", "1 mm step in z (§6.3)", {kPrototypeLaser, kPrototypeCamera, kMagFloor}},
      {"step-yaw", "1 degree step in yaw (§6.3)", {kPrototypeLaser, kPrototypeCamera, kMagFloor}},
      {"square", "square at 300 mm/s (§6.4, Fig. 6.12 and 6.14)", {kPrototypeLaser, kPrototypeCamera}},
      {"xramp", "x ramps at 500 mm/s (§6.4, Fig. 6.16)", {kPrototypeCamera}},
      {"rectangle", "the MagFloor's full rectangle at 500 mm/s (§6.4, Fig. 6.17)", {kMagFloor}},
      {"yaw-spin", "yaw ramp at 75 deg/s (§6.4, Fig. 6.13, 6.15, 6.18)", {kPrototypeLaser, kPrototypeCamera, kMagFloor}},
      {"circle", "circles at three speeds, the middle loop (§6.4, Fig. 6.19-6.20)", {kPrototypeCamera, kMagFloor}},
      {"figure-eight", "figure-eights at three speeds (§6.4, Fig. 6.21)", {kMagFloor}},
      {"max-speed", "the fastest x ramp and yaw spin without a shut-off, with and without the estimator (§6.4, §7.2)",
       {kMagFloor}},
      {"estimator", "the §7.2 comparisons with and without the state estimator", {kPrototypeCamera, kMagFloor}},
      {"ilc", "§7.4: error per ILC iteration on the x ramp and the circle", {kPrototypeCamera, kMagFloor}},
  };
  return list;
}

const ExperimentInfo* find_experiment(const std::string& name) {
  for (const auto& e : experiment_list())
    if (e.name == name) return &e;
  return nullptr;
}

ExperimentResult run_experiment(const std::string& name, const ExperimentContext& context) {
  const ExperimentInfo* info = find_experiment(name);
  if (!info) throw std::invalid_argument("no experiment named '" + name + "' (see ./magfloor experiment --list)");
  const auto& where = info->installations;
  if (std::find(where.begin(), where.end(), context.installation.name()) == where.end())
    throw std::invalid_argument(name + " is not a thesis experiment on " + context.installation.name());
  if (!context.model || !context.models) throw std::invalid_argument("the experiment needs the plant and harmonic models");
  ExperimentResult r;
  r.experiment = name;
  r.installation = context.installation.name();
  r.seed = context.seed;
  {
    Lab lab(context, r);
    try {
      functions().at(name)(lab);
    } catch (const std::runtime_error& e) {
      r.failure = e.what();
      lab.keep_failed_run();
    }
  }
  return r;
}

}  // namespace mf::experiment
