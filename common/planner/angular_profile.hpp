#pragma once
// The elapsed-time angular profile of thesis Appendix A.1 (eq. A.11-A.15): phi accelerates at alpha, holds
// omega_max, and decelerates to rest exactly at the total angle (2 pi n for n loops). When the path is too short
// to reach omega_max, the profile peaks lower (a triangle) so that it still ends at rest on the total angle.
namespace mf::planner {

class AngularProfile {
 public:
  AngularProfile(double omega_max_rad_per_s, double alpha_rad_per_s2, double total_angle_rad);
  double angle(double t_s) const;         // phi(t)
  double rate(double t_s) const;          // dphi/dt
  double duration_s() const { return 2 * t_accel_ + t_constant_; }
  double peak_rate() const { return omega_; }

 private:
  double omega_, alpha_, total_;
  double t_accel_, phi_accel_, t_constant_;
};

}  // namespace mf::planner
