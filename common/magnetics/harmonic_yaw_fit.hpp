#pragma once
// Fitting the harmonic model's relative-yaw terms (common/magnetics/harmonic_model.hpp; beyond the thesis, issue 23)
// to the ground-truth table's turned slices, once §2.4's aligned model is fitted (harmonic_fit.hpp).
#include <vector>

#include "common/magnetics/harmonic_model.hpp"
#include "common/magnetics/wrench_table.hpp"

namespace mf::magnetics {

// A quantity sampled at each cz, as a quadratic in cz by least squares (the fits' common last step).
Quadratic fit_quadratic(const std::vector<double>& cz, const std::vector<double>& v);

// Fills c.yaw from the table's yaw samples at the fit's cz slices; u0 and u1 as the model's regions.
void fit_relative_yaw(const WrenchTable& table, const std::vector<double>& czs, double u0, double u1,
                      HarmonicCoefficients& c);

}  // namespace mf::magnetics
