#pragma once
// An experiment's files (issue 11): DIR/metrics.json ({"experiment", "installation", "seed", "metrics", "thesis"}),
// DIR/series_<run>.csv at 1 kHz, DIR/plots.json for tools/experiment/plot.py; and the side-by-side REPORT.md.
#include <filesystem>
#include <vector>

#include "common/experiment/experiments.hpp"

namespace mf::experiment {

// Throws std::runtime_error naming a file that cannot be written.
void write_result(const std::filesystem::path& dir, const ExperimentResult& r);

struct ReportEntry {
  ExperimentResult result;        // runs may be dropped: the report needs metrics, plots and notes
  std::filesystem::path dir;      // relative to the report
  double wall_s = 0;
};
// `preamble`: hand-written Markdown (how to read it, what was calibrated, what differs) placed before the tables.
void write_report(const std::filesystem::path& file, const std::vector<ReportEntry>& entries, double total_wall_s,
                  const std::string& preamble = "");

}  // namespace mf::experiment
