#pragma once
// Currents from the desired wrench (thesis §4.3): the Moore-Penrose pseudo-inverse of Gamma (eq. 4.6), the
// minimum-norm (minimum-energy) solution, and its recalculation when coils saturate (§4.3.1, eq. 4.8-4.10):
// saturated coils are held at the limit, their wrench subtracted, and the rest solved again, repeated while the
// achieved wrench misses the desired one and fewer than 8 coils are saturated. Fixed-size: no heap.
#include <array>

#include "common/magnetics/wrench_matrix.hpp"

namespace mf::control {

using CurrentVector = Eigen::Matrix<double, mf::magnetics::kMaxActiveCoils, 1>;
using Wrench6 = Eigen::Matrix<double, 6, 1>;

struct AllocationSettings {
  double current_limit_a = 9;    // |I_sat| (§4.3.1)
  int max_saturated_coils = 8;   // stop recalculating at this many
  double wrench_tolerance = 1e-6;  // relative: the achieved wrench "matches" the desired one within this
  int max_iterations = 36;
};

enum class AllocationStatus : uint8_t {
  kExact,           // the pseudo-inverse's currents are all within the limit
  kReallocated,     // some coils saturated; the rest made up the wrench
  kSaturated,       // the wrench could not be reached (8 or more saturated, or no freedom left)
  kSingular,        // Gamma Gamma^T not invertible: too few coils under the array
};

struct AllocationResult {
  CurrentVector current_a = CurrentVector::Zero();  // per active coil, within the limit
  Wrench6 achieved = Wrench6::Zero();               // Gamma * I
  int saturated = 0;
  int iterations = 0;
  AllocationStatus status = AllocationStatus::kExact;
};

class WrenchAllocator {
 public:
  void configure(const AllocationSettings& s) { s_ = s; }
  // `count` active columns of gamma; `wrench_in_mover` the desired wrench (eq. 4.7 already applied).
  const AllocationResult& allocate(const mf::magnetics::WrenchMatrix& gamma, int count, const Wrench6& wrench_in_mover);
  // eq. 4.6 alone, on the columns not masked out: I = G^T (G G^T)^-1 w. False if G G^T is singular.
  static bool pseudo_inverse_solve(const mf::magnetics::WrenchMatrix& gamma, const std::array<bool, 36>& use, int count,
                                   const Wrench6& w, CurrentVector& current);

 private:
  AllocationSettings s_;
  AllocationResult r_;
};

}  // namespace mf::control
