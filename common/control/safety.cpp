#include "common/control/safety.hpp"

#include <cmath>

#include <fmt/format.h>

#include "common/geometry/euler.hpp"

namespace mf::control {

const char* shutoff_name(Shutoff s) {
  switch (s) {
    case Shutoff::kNone: return "none";
    case Shutoff::kPoseStale: return "pose not updated for 5 frames";
    case Shutoff::kXyError: return "x or y too far from the target";
    case Shutoff::kYawError: return "yaw too far from the target";
    case Shutoff::kCoilsOutOfRange: return "too many active coils outside the model's cz range";
    case Shutoff::kRampLag: return "fell behind the ramp";
    case Shutoff::kPoseInvalid: return "pose invalid or not finite";
    case Shutoff::kSectionFault: return "a stator section under the mover faulted or went fail-safe";
    case Shutoff::kSectionSilent: return "a stator section under the mover stopped reporting";
    case Shutoff::kSectionNotDriving: return "a stator section under the mover stopped driving its coils (drives off, idle or self-test)";
    case Shutoff::kOperator: return "disabled by the operator";
    case Shutoff::kAllocation: return "too few coils under the mover to make the wrench";
  }
  return "?";
}

bool shutoff_names_section(Shutoff s) {
  return s == Shutoff::kSectionFault || s == Shutoff::kSectionSilent || s == Shutoff::kSectionNotDriving;
}

std::string shutoff_detail(Shutoff s, double value, int section) {
  if (shutoff_names_section(s)) return fmt::format("section {}", section);
  switch (s) {
    case Shutoff::kPoseStale: return fmt::format("{:g} controller cycles without a new frame", value);
    case Shutoff::kXyError:
    case Shutoff::kRampLag: return fmt::format("{:.1f} mm", value * 1e3);
    case Shutoff::kYawError: return fmt::format("{:.1f} deg", value * 180 / M_PI);
    case Shutoff::kCoilsOutOfRange: return fmt::format("{:g} coils", value);
    default: return "";
  }
}

int SafetyMonitor::coils_out_of_range(const Vector6& pose, const ActiveCoils& active) const {
  const Eigen::Matrix3d r = mf::geometry::rotation_xyz(pose[kAlpha], pose[kBeta], pose[kGamma]);
  const Eigen::Vector3d m = pose.head<3>();
  int n = 0;
  for (int i = 0; i < active.count; ++i) {
    const double cz = mf::geometry::global_to_mover(r, m, active.coils.position_in_global.col(i)).z();
    if (cz < s_.model_cz_min_m || cz > s_.model_cz_max_m) ++n;
  }
  return n;
}

SafetyVerdict SafetyMonitor::check(const SafetyInputs& in) const {
  SafetyVerdict v;
  if (!in.pose_valid || !in.measured || !in.measured->allFinite()) {  // NaN never reaches the PIDs
    v.reason = Shutoff::kPoseInvalid;
    return v;
  }
  if (in.pose_stale || in.cycles_since_new_frame >= s_.stale_cycles) {  // (1)
    v.reason = Shutoff::kPoseStale;
    v.value = in.cycles_since_new_frame;
    return v;
  }
  const Vector6& x = *in.measured;
  const Vector6& r = *in.reference;
  const double ex = r[kX] - x[kX], ey = r[kY] - x[kY];
  if (std::abs(ex) > s_.max_xy_error_m || std::abs(ey) > s_.max_xy_error_m) {  // (2)
    v.reason = Shutoff::kXyError;
    v.value = std::max(std::abs(ex), std::abs(ey));
    return v;
  }
  if (std::abs(r[kGamma] - x[kGamma]) > s_.max_yaw_error_rad) {  // (3)
    v.reason = Shutoff::kYawError;
    v.value = std::abs(r[kGamma] - x[kGamma]);
    return v;
  }
  if (in.active) {  // (4)
    v.coils_out_of_range = coils_out_of_range(x, *in.active);
    if (v.coils_out_of_range > s_.max_coils_out_of_range) {
      v.reason = Shutoff::kCoilsOutOfRange;
      v.value = v.coils_out_of_range;
      return v;
    }
  }
  if (in.reference_velocity && in.reference_velocity->head<2>().norm() > 0) {  // behind a ramp
    const double lag = std::hypot(ex, ey);
    if (lag > s_.max_ramp_lag_m) {
      v.reason = Shutoff::kRampLag;
      v.value = lag;
      return v;
    }
  }
  return v;
}

}  // namespace mf::control
