// magfloor-experiment: the thesis's experiments on the in-process harness (issue 11).
//   magfloor-experiment NAME [--installation X] [--out DIR] [--seed N] [--iterations N]
//   magfloor-experiment all [--out DIR]      every experiment on every installation it applies to, and REPORT.md
//   magfloor-experiment --list
// Plots are drawn afterwards from DIR/plots.json by tools/experiment/plot.py (./magfloor experiment does both).
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "common/config/loader.hpp"
#include "common/config/parameters.hpp"
#include "common/experiment/experiments.hpp"
#include "common/experiment/output.hpp"

namespace fs = std::filesystem;
namespace mx = mf::experiment;

namespace {

struct Models {
  mf::magnetics::HarmonicModel harmonic = mf::magnetics::HarmonicModel::load(mf::magnetics::default_harmonic_model_path());
  std::map<std::string, std::shared_ptr<const mf::plant::PlantModels>> plant;
  std::shared_ptr<const mf::plant::PlantModels> for_installation(const mf::config::Installation& inst) {
    auto& m = plant[inst.name()];
    if (!m) m = mf::plant::load_plant_models(inst);
    return m;
  }
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

mx::ExperimentResult run_one(Models& models, const std::string& name, const std::string& installation, uint64_t seed,
                             int iterations, const std::vector<std::string>& sets, const fs::path& out,
                             bool quiet_progress) {
  mx::ExperimentContext c;
  c.installation = mf::config::load_installation_file(mf::config::find_installation(installation, mf::config::default_config_dirs()));
  for (const auto& kv : sets) {  // "what if": a parameter changed, validated as at load
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--set wants PATH=VALUE, got '" + kv + "'");
    if (auto why = mf::config::set_parameter(c.installation, kv.substr(0, eq), std::stod(kv.substr(eq + 1))); !why.empty())
      throw std::invalid_argument("--set " + kv + ": " + why);
  }
  c.models = models.for_installation(c.installation);
  c.model = &models.harmonic;
  c.seed = seed;
  c.iterations = iterations;
  if (!quiet_progress) c.progress = [](const std::string& p) { std::cerr << "  " << p << "\n"; };
  auto r = mx::run_experiment(name, c);
  mx::write_result(out, r);
  return r;
}

void print_metrics(const mx::ExperimentResult& r) {
  std::map<std::string, double> thesis(r.thesis.begin(), r.thesis.end());
  std::cout << fmt::format("{} on {} (seed {}, {:.1f} s simulated)\n", r.experiment, r.installation, r.seed, r.simulated_s);
  std::cout << fmt::format("  {:<44} {:>12} {:>12}\n", "metric", "thesis", "ours");
  for (const auto& [k, v] : r.metrics) {
    const auto it = thesis.find(k);
    std::cout << fmt::format("  {:<44} {:>12} {:>12.5g}\n", k, it == thesis.end() ? "" : fmt::format("{:.5g}", it->second), v);
  }
  for (const auto& n : r.notes) std::cout << "  note: " << n << "\n";
  if (!r.failure.empty()) std::cout << "  FAILED: " << r.failure << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"MagFloor: the thesis's experiments in simulation, side by side with its results"};
  std::string name, installation, out;
  uint64_t seed = 1;
  int iterations = 0;
  bool list = false;
  std::vector<std::string> sets;
  app.add_option("name", name, "experiment, or 'all'");
  app.add_option("--installation", installation, "installation (default: prototype64-camera where it applies)");
  app.add_option("--out", out, "output directory");
  app.add_option("--seed", seed, "random seed of the plant, sensors and drives")->capture_default_str();
  app.add_option("--iterations", iterations, "ILC iterations (default: the thesis's)");
  app.add_flag("--list", list, "list the experiments and where they apply");
  app.add_option("--set", sets, "PATH=VALUE: change a parameter of the installation first (e.g. "
                               "controller.levitation_height_m=0.0065)");
  CLI11_PARSE(app, argc, argv);
  if (list || name.empty()) {
    for (const auto& e : mx::experiment_list()) {
      std::string where;
      for (const auto& i : e.installations) where += (where.empty() ? "" : ", ") + i;
      std::cout << fmt::format("{:<14} {}\n{:<14} on: {}\n", e.name, e.summary, "", where);
    }
    return name.empty() && !list ? 2 : 0;
  }
  try {
    Models models;
    if (name == "all") {
      const fs::path root = out.empty() ? fs::path("docs/experiments") : fs::path(out);
      std::vector<std::pair<std::string, std::string>> jobs;
      for (const auto& e : mx::experiment_list())
        for (const auto& i : e.installations) jobs.emplace_back(e.name, i);
      std::vector<mx::ReportEntry> entries;
      const auto t0 = std::chrono::steady_clock::now();
      int failures = 0;
      for (size_t k = 0; k < jobs.size(); ++k) {
        const auto& [exp, inst] = jobs[k];
        const fs::path rel = fs::path(exp) / inst;
        const auto t1 = std::chrono::steady_clock::now();
        std::cerr << fmt::format("[{}/{}] {} on {} ...\n", k + 1, jobs.size(), exp, inst);
        try {
          auto r = run_one(models, exp, inst, seed, iterations, sets, root / rel, true);
          r.runs.clear();
          if (!r.failure.empty()) {
            ++failures;
            std::cerr << fmt::format("[{}/{}] {} on {} did not finish: {}\n", k + 1, jobs.size(), exp, inst, r.failure);
          }
          const double wall = seconds_since(t1);
          std::cerr << fmt::format("[{}/{}] {} on {}: {:.1f} s ({:.0f} s simulated)\n", k + 1, jobs.size(), exp, inst, wall,
                                   r.simulated_s);
          entries.push_back({std::move(r), rel, wall});
        } catch (const std::exception& e) {
          ++failures;
          std::cerr << fmt::format("[{}/{}] {} on {} FAILED: {}\n", k + 1, jobs.size(), exp, inst, e.what());
          mx::ExperimentResult r;
          r.experiment = exp;
          r.installation = inst;
          r.seed = seed;
          r.notes.push_back(std::string("FAILED: ") + e.what());
          entries.push_back({std::move(r), rel, seconds_since(t1)});
        }
      }
      std::string preamble;
      if (std::ifstream in("tools/experiment/report_preamble.md"); in) preamble.assign(std::istreambuf_iterator<char>(in), {});
      mx::write_report(root / "REPORT.md", entries, seconds_since(t0), preamble);
      std::cerr << fmt::format("all: {} experiments in {:.0f} s, {} failed; {}\n", jobs.size(), seconds_since(t0), failures,
                               (root / "REPORT.md").string());
      return failures ? 1 : 0;
    }
    const auto* info = mx::find_experiment(name);
    if (!info) {
      std::cerr << "no experiment named '" << name << "'; --list shows them\n";
      return 2;
    }
    if (installation.empty()) {
      installation = info->installations.front();
      for (const auto& i : info->installations)
        if (i == "prototype64-camera") installation = i;
    }
    const fs::path dir = out.empty() ? fs::path("build/experiments") / name / installation : fs::path(out);
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run_one(models, name, installation, seed, iterations, sets, dir, false);
    print_metrics(r);
    std::cout << fmt::format("  {:.1f} s wall; files in {}\n", seconds_since(t0), dir.string());
    return r.failure.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "experiment: " << e.what() << "\n";
    return 2;
  }
}
