#pragma once
// Fitting the harmonic model (thesis §2.4) to the ground-truth wrench table by least squares, reproducibly: the
// same table gives the same coefficients. The aligned (zero relative yaw) slices of the table fit §2.4's model; the
// others its relative-yaw terms.
#include <string>
#include <vector>

#include "common/magnetics/harmonic_model.hpp"
#include "common/magnetics/wrench_table.hpp"

namespace mf::magnetics {

struct FitOptions {
  double center_half_width_m = 0.1143;  // U0 = 2.25 tau: inside, eq. 2.8 holds to within a few per cent
  double edge_end_m = 0.240;
  int fit_cz_count = 11;                // table cz samples used (0.5 to 10.5 mm)
};

HarmonicCoefficients fit_harmonic_model(const WrenchTable& table, double center_of_mass_z_m,
                                        const FitOptions& options);

// RMS error of the model against the table as a percentage of each component's peak (over every yaw), by region
// and band of relative yaw (folded into 0-45 degrees by the quarter turn's mirror).
struct FitErrorRow {
  std::string region;     // "center", "edge", "corner" or "all"
  double yaw_from_deg;    // the band's yaw samples, inclusive
  double yaw_to_deg;
  double rms_pct[6];      // Fx Fy Fz Tx Ty Tz
};
std::vector<FitErrorRow> fit_errors(const HarmonicModel& model, const WrenchTable& table, int cz_count);

}  // namespace mf::magnetics
