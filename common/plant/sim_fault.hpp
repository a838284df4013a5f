#pragma once
// Fault injections the plant simulator takes on command (`magfloorctl simfault sim ...`):
//   occlude on|off              the camera loses the mover's markers (Vicon sends its zero object)
//   block-laser HEAD on|off     laser head 1-8 sees nothing
//   force FX FY FZ [TX TY TZ]   a steady disturbance at the centre of mass, N and N*m, global axes (0 0 0 ends it)
//   push VX VY VZ [WX WY WZ]    an instant change of velocity, m/s and rad/s
//   place X Y [YAW]             put the mover down on the stator there (m, rad)
#include <string>

#include <Eigen/Core>

namespace mf::plant {

struct SimFault {
  enum Kind { kOcclude, kBlockLaser, kForce, kPush, kPlace } kind = kOcclude;
  bool on = false;
  int head = 0;  // 0-based
  Eigen::Matrix<double, 6, 1> values = Eigen::Matrix<double, 6, 1>::Zero();
};

// Empty string when parsed, else what is wrong.
std::string parse_sim_fault(const std::string& text, SimFault& out);

}  // namespace mf::plant
