#include "common/experiment/series.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace mf::experiment {

namespace {

constexpr const char* kAxes[] = {"x_m", "y_m", "z_m", "alpha_rad", "beta_rad", "gamma_rad"};
constexpr const char* kRates[] = {"x_m_per_s", "y_m_per_s", "z_m_per_s", "alpha_rad_per_s", "beta_rad_per_s", "gamma_rad_per_s"};
constexpr const char* kEfforts[] = {"fx_n", "fy_n", "fz_n", "tx_nm", "ty_nm", "tz_nm"};

void header(std::ostream& o) {
  o << "time_s";
  for (const char* a : kAxes) o << ",ref_" << a;
  for (const char* r : kRates) o << ",ref_vel_" << r;
  for (const char* group : {"ref_used", "measured", "controlled", "true"})
    for (const char* a : kAxes) o << ',' << group << '_' << a;
  for (const char* group : {"effort", "feedforward", "magnetic"})
    for (const char* e : kEfforts) o << ',' << group << '_' << e;
  o << ",active_coils,max_current_a,saturated_coils,supply_current_a,controller_state,touching\n";
}

}  // namespace

void write_series_csv(const std::filesystem::path& file, const std::vector<mf::harness::Sample>& samples) {
  std::ofstream o(file);
  if (!o) throw std::runtime_error("cannot write " + file.string());
  header(o);
  fmt::memory_buffer line;
  for (const auto& s : samples) {
    line.clear();
    fmt::format_to(std::back_inserter(line), "{:.17g}", s.time_s);
    for (const auto* v : {&s.reference, &s.reference_velocity, &s.reference_used, &s.measured, &s.controlled, &s.truth, &s.effort, &s.feedforward, &s.magnetic_wrench})
      for (int a = 0; a < 6; ++a) fmt::format_to(std::back_inserter(line), ",{:.17g}", (*v)[a]);
    fmt::format_to(std::back_inserter(line), ",{},{:.17g},{},{:.17g},{},{}\n", s.active_coils, s.max_current_a, s.saturated_coils,
                   s.supply_current_a, static_cast<int>(s.controller_state), s.touching ? 1 : 0);
    o.write(line.data(), static_cast<std::streamsize>(line.size()));
  }
  if (!o) throw std::runtime_error("cannot write " + file.string());
}

std::vector<mf::harness::Sample> read_series_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::string line;
  std::getline(in, line);
  std::vector<mf::harness::Sample> out;
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    if (v.size() != 1 + 9 * 6 + 6) throw std::runtime_error(fmt::format("{}:{}: {} columns, expected 61", file.string(), row, v.size()));
    mf::harness::Sample s;
    size_t k = 0;
    s.time_s = v[k++];
    for (auto* g : {&s.reference, &s.reference_velocity, &s.reference_used, &s.measured, &s.controlled, &s.truth, &s.effort, &s.feedforward, &s.magnetic_wrench})
      for (int a = 0; a < 6; ++a) (*g)[a] = v[k++];
    s.active_coils = static_cast<int>(v[k++]);
    s.max_current_a = v[k++];
    s.saturated_coils = static_cast<int>(v[k++]);
    s.supply_current_a = v[k++];
    s.controller_state = static_cast<uint8_t>(v[k++]);
    s.touching = v[k++] != 0;
    out.push_back(s);
  }
  return out;
}

}  // namespace mf::experiment
