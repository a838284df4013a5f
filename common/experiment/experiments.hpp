#pragma once
// The thesis's experiments (ch. 6-7) on the in-process harness, with the thesis's settings per installation and
// its published figures beside ours (issue 11). Each experiment drives the planner as an operator would (goals,
// shapes, learning runs), records the 1 kHz series and computes its metrics with common/experiment/metrics.
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/config/magfloor_config.pb.h"
#include "common/harness/closed_loop.hpp"

namespace mf::experiment {

struct ExperimentInfo {
  std::string name;
  std::string summary;
  std::vector<std::string> installations;  // where the thesis ran it
};
const std::vector<ExperimentInfo>& experiment_list();
const ExperimentInfo* find_experiment(const std::string& name);

struct Plot {
  std::string file;                 // PNG name within the output directory
  std::string kind;                 // "axes": six stacked axes against time; "xy": the x-y view
  std::vector<std::string> series;  // run labels (series_<label>.csv), overlaid
  std::string title;
};

struct Run {
  std::string label;
  mf::harness::Samples samples;
};

struct ExperimentResult {
  std::string experiment, installation;
  uint64_t seed = 1;
  std::vector<std::pair<std::string, double>> metrics;  // ours, SI-suffixed names
  std::vector<std::pair<std::string, double>> thesis;   // the thesis's, same names
  std::vector<Run> runs;
  std::vector<Plot> plots;
  std::vector<std::string> notes;  // settings chosen where the thesis is silent, what differs and why
  double simulated_s = 0;
  std::string failure;  // why the experiment could not finish ("" when it did); its last run is kept as "at-failure"
};

struct ExperimentContext {
  mf::config::Installation installation;
  std::shared_ptr<const mf::plant::PlantModels> models;
  const mf::magnetics::HarmonicModel* model = nullptr;
  uint64_t seed = 1;
  int iterations = 0;  // ILC iterations; 0: the thesis's number
  std::function<void(const std::string&)> progress;
};

// Throws std::invalid_argument for an unknown experiment or one the installation cannot run. A run that fails
// (shut-off, tripped supply, refused goal) ends the experiment with `failure` set and the metrics so far.
ExperimentResult run_experiment(const std::string& name, const ExperimentContext& context);

}  // namespace mf::experiment
