#pragma once
// The harness's 1 kHz record as CSV (issue 11): one row per controller period, SI units with the unit in each
// column name, 17 significant digits so that a file reads back bit for bit.
#include <filesystem>
#include <vector>

#include "common/harness/closed_loop.hpp"

namespace mf::experiment {

// Throws std::runtime_error naming the file when it cannot be written or read.
void write_series_csv(const std::filesystem::path& file, const std::vector<mf::harness::Sample>& samples);
std::vector<mf::harness::Sample> read_series_csv(const std::filesystem::path& file);

}  // namespace mf::experiment
