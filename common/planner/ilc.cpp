#include "common/planner/ilc.hpp"

#include <algorithm>
#include <complex>
#include <stdexcept>

#include <unsupported/Eigen/FFT>

namespace mf::planner {

std::vector<double> fft_low_pass(const std::vector<double>& signal, double step_s, double cutoff_hz) {
  const size_t n = signal.size();
  if (n < 2) return signal;
  // Even extension (x, reversed x): periodic without a jump at the ends.
  std::vector<double> ext(signal);
  ext.insert(ext.end(), signal.rbegin(), signal.rend());
  const size_t m = ext.size();
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, ext);
  const double df = 1.0 / (static_cast<double>(m) * step_s);
  for (size_t k = 0; k < m; ++k) {
    const size_t f = std::min(k, m - k);  // bin k and m - k are the same frequency
    if (static_cast<double>(f) * df > cutoff_hz) spectrum[k] = 0;
  }
  std::vector<double> out;
  fft.inv(out, spectrum);
  out.resize(n);
  return out;
}

IlcSummary ilc_update(Trajectory& t, const std::vector<Vector6>& measured, const IlcSettings& s) {
  const size_t n = t.size();
  if (measured.size() != n) throw std::invalid_argument("ILC needs one measurement per trajectory step");
  if (t.feedforward.size() != n) t.feedforward.assign(n, Vector6::Zero());
  const double ts = t.step_s;
  // Measurement derivative as the controller's (Algorithm 4.1 lines 4 and 12).
  const double g = std::min(1.0, ts / s.derivative_filter_s);
  std::vector<Vector6> xdot(n, Vector6::Zero());
  for (size_t i = 1; i < n; ++i) xdot[i] = (1 - g) * xdot[i - 1] + g * (measured[i] - measured[i - 1]) / ts;
  auto ahead = [&](size_t i, int lead) { return std::min(n - 1, i + static_cast<size_t>(lead)); };

  IlcSummary summary;
  std::vector<Vector6> u(n);
  for (size_t i = 0; i < n; ++i) {
    const Vector6 rdot = i > 0 ? Vector6((t.position[i] - t.position[i - 1]) / ts) : Vector6::Zero();
    const Vector6 e = t.position[i] - measured[ahead(i, s.position_lead_steps)];
    const Vector6 edot = rdot - xdot[ahead(i, s.derivative_lead_steps)];
    u[i] = t.feedforward[i] + s.kp.cwiseProduct(e) + s.kd.cwiseProduct(edot);  // eq. 7.3
    summary.mean_abs_error += e.cwiseAbs() / static_cast<double>(n);
    summary.max_abs_error = summary.max_abs_error.cwiseMax(e.cwiseAbs());
  }
  if (s.filter) {
    std::vector<double> axis(n);
    for (int a = 0; a < 6; ++a) {
      for (size_t i = 0; i < n; ++i) axis[i] = u[i][a];
      const auto f = fft_low_pass(axis, ts, s.cutoff_hz);
      for (size_t i = 0; i < n; ++i) u[i][a] = f[i];
    }
  }
  t.feedforward = std::move(u);
  return summary;
}

}  // namespace mf::planner
