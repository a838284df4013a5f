#pragma once
// The smooth ramp of thesis Appendix A (eq. A.1-A.10), in vector form so that one algorithm serves the x-y pair
// (N = 2: both axes together, the velocity pointing at the goal) and the single axes z, alpha, beta, gamma (N = 1).
// cos and sin of the atan2 angles of A.4-A.10 are the components of unit vectors here. The reference keeps its
// velocity between steps, so a goal changed mid-motion bends the velocity smoothly (Fig. A.1).
#include <cmath>

#include <Eigen/Core>

namespace mf::planner {

template <int N>
class VectorRamp {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;

  struct Step {
    Vec position;
    Vec velocity;
    bool arrived;  // on the goal, at rest
  };

  // max_speed v_max and acceleration a (units of the axes per s and s^2), time step ts (s).
  void set_limits(double max_speed, double acceleration, double ts) {
    v_max_ = max_speed;
    a_ = acceleration;
    ts_ = ts;
  }
  // Starts at `position` (the current reference), at rest or moving with `velocity`.
  void reset(const Vec& position, const Vec& velocity = Vec::Zero()) {
    position_ = position;
    goal_ = position;
    velocity_ = velocity;
  }
  // Where the ramp comes to rest if it decelerates from now on (eq. A.3 along the velocity).
  Vec stopping_point() const {
    const double v = velocity_.norm();
    return v > 0 ? Vec(position_ + velocity_ / v * (v * v / (2 * a_))) : position_;
  }
  // A new end goal; the velocity carries over (eq. A.5 turns it towards the new goal).
  void set_goal(const Vec& goal) { goal_ = goal; }
  const Vec& goal() const { return goal_; }
  const Vec& position() const { return position_; }
  const Vec& velocity() const { return velocity_; }

  Step step() {
    const Vec to_goal = goal_ - position_;
    const double d_rem = to_goal.norm();                 // eq. A.1
    const double v = velocity_.norm();                   // eq. A.2
    const double d_stop = v * v / (2 * a_);              // eq. A.3
    const double dv = a_ * ts_;                          // the velocity changes by at most a ts a step
    if (d_rem <= a_ * ts_ * ts_ && v <= dv) {            // the smallest step the ramp can take: snap on
      position_ = goal_;
      velocity_.setZero();
      return {position_, velocity_, true};
    }
    if (d_rem == 0 || std::abs(d_rem - v * ts_) < d_stop) {
      // Decelerate one frame early (eq. A.9-A.10), against the current velocity; never past rest. Also on the goal
      // while still moving too fast to snap: eq. A.4's direction to the goal (to_goal / d_rem) is undefined there.
      velocity_ = (v <= dv) ? Vec::Zero() : Vec(velocity_ - velocity_ / v * dv);
    } else if (std::abs(d_rem - 2 * v * ts_) > d_stop) {
      // Accelerate (eq. A.4-A.7) towards the speed v_max pointing at the goal; within a ts of it, take it.
      const Vec v_target = to_goal / d_rem * v_max_;     // eq. A.4-A.5
      const Vec dv_vec = v_target - velocity_;
      const double gap = dv_vec.norm();
      velocity_ = (gap <= dv) ? v_target : Vec(velocity_ + dv_vec / gap * dv);  // eq. A.6-A.7
    }
    position_ += velocity_ * ts_;                        // eq. A.8
    return {position_, velocity_, false};
  }

 private:
  double v_max_ = 0.3, a_ = 2.5, ts_ = 0.001;
  Vec position_ = Vec::Zero();
  Vec goal_ = Vec::Zero();
  Vec velocity_ = Vec::Zero();
};

}  // namespace mf::planner
