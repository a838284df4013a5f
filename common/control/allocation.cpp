#include "common/control/allocation.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace mf::control {

using mf::magnetics::WrenchMatrix;

bool WrenchAllocator::pseudo_inverse_solve(const WrenchMatrix& gamma, const std::array<bool, 36>& use, int count,
                                           const Wrench6& w, CurrentVector& current) {
  WrenchMatrix g = gamma;
  for (int i = 0; i < mf::magnetics::kMaxActiveCoils; ++i)
    if (i >= count || !use[i]) g.col(i).setZero();
  const Eigen::Matrix<double, 6, 6> ggt = g * g.transpose();
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(ggt);
  // Singular when a direction has no authority: the smallest pivot against the largest.
  const auto d = ldlt.vectorD();
  if (ldlt.info() != Eigen::Success || !(d.minCoeff() > 1e-12 * d.maxCoeff()) || !(d.maxCoeff() > 0)) return false;
  current = g.transpose() * ldlt.solve(w);  // eq. 4.6
  return current.allFinite();
}

const AllocationResult& WrenchAllocator::allocate(const WrenchMatrix& gamma, int count, const Wrench6& w) {
  std::array<bool, 36> free{};
  for (int i = 0; i < count; ++i) free[i] = true;
  r_.current_a.setZero();
  r_.saturated = 0;
  r_.iterations = 1;
  r_.status = AllocationStatus::kExact;
  if (!pseudo_inverse_solve(gamma, free, count, w, r_.current_a)) {
    r_.current_a.setZero();
    r_.achieved.setZero();
    r_.status = AllocationStatus::kSingular;
    return r_;
  }
  const double limit = s_.current_limit_a;
  const double tolerance = s_.wrench_tolerance * std::max(1.0, w.norm());
  CurrentVector sat = CurrentVector::Zero();  // the saturated coils' held currents
  while (true) {
    // eq. 4.8: the coils over the limit join the saturated set, held at the limit with their sign.
    int newly = 0;
    for (int i = 0; i < count; ++i) {
      if (free[i] && std::abs(r_.current_a[i]) > limit) {
        free[i] = false;
        sat[i] = std::copysign(limit, r_.current_a[i]);
        ++r_.saturated;
        ++newly;
      }
    }
    if (newly == 0) break;  // every free current is within the limit
    for (int i = 0; i < count; ++i)
      if (!free[i]) r_.current_a[i] = sat[i];
    r_.status = AllocationStatus::kReallocated;
    const Wrench6 achieved_now = gamma * r_.current_a;
    if ((achieved_now - w).norm() <= tolerance) break;
    if (r_.saturated >= s_.max_saturated_coils || r_.iterations >= s_.max_iterations) {
      r_.status = AllocationStatus::kSaturated;
      break;
    }
    const Wrench6 w_sat = gamma * sat;  // eq. 4.9
    const Wrench6 w_rem = w - w_sat;
    CurrentVector rem;
    ++r_.iterations;
    if (!pseudo_inverse_solve(gamma, free, count, w_rem, rem)) {  // eq. 4.10 on the unsaturated coils
      r_.status = AllocationStatus::kSaturated;
      break;
    }
    for (int i = 0; i < count; ++i) r_.current_a[i] = free[i] ? rem[i] : sat[i];
  }
  // Whatever stopped the loop, nothing leaves above the limit.
  for (int i = 0; i < count; ++i)
    if (std::abs(r_.current_a[i]) > limit) r_.current_a[i] = std::copysign(limit, r_.current_a[i]);
  r_.achieved = gamma * r_.current_a;
  if (r_.status == AllocationStatus::kReallocated && (r_.achieved - w).norm() > tolerance)
    r_.status = AllocationStatus::kSaturated;
  return r_;
}

}  // namespace mf::control
