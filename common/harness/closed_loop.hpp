#pragma once
// The whole MagFloor loop in one process, in lockstep with simulated time (issue 11): the plant with its camera or
// laser models, the datagrams they would send encoded and decoded by the gateways' codecs, pose fusion, the planner,
// the controller, and one amplifier section controller with its simulated drives and supply per stator section.
// The same cores and the same IDL translations as the services, wired without DDS: what a service takes from a
// topic, the harness hands over directly. Deterministic for a seed; as fast as the machine runs it.
//
// Timing within each 1 ms controller period (plant steps of 0.1 ms): the planner and the controller run at its
// start and their targets go out on the fieldbus cycle of that instant, as TwinCAT's synchronised tasks do (§3.2);
// the fieldbus runs every 0.5 ms (the drives act on a target one cycle after it is sent, §3.3.2); the plant feels
// each cycle's coil currents 0.2 ms into it, the drives' rise time for small steps (§3.3.1). Sensor frames reach
// fusion at the plant step their delivery falls in.
#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/config/magfloor_config.pb.h"
#include "common/control/controller.hpp"
#include "common/drive/from_config.hpp"
#include "common/magnetics/harmonic_model.hpp"
#include "common/planner/planner.hpp"
#include "common/plant/camera_model.hpp"
#include "common/plant/from_config.hpp"
#include "common/plant/laser_model.hpp"
#include "common/sensing/pose_fusion.hpp"
#include "common/stator/coil_map.hpp"
#include "coils.h"
#include "pose.h"
#include "reference.h"
#include "sensor.h"
#include "common/sensing/vicon_codec.hpp"

namespace mf::harness {

using Vector6 = Eigen::Matrix<double, 6, 1>;

// What the harness records each controller period (1 kHz): the experiments' time series.
struct Sample {
  double time_s = 0;
  Vector6 reference = Vector6::Zero();       // the planner's, z as the gap
  Vector6 reference_velocity = Vector6::Zero();  // m/s and rad/s
  Vector6 reference_used = Vector6::Zero();  // the controller's, z raised by the coil height (§4.4.2)
  Vector6 measured = Vector6::Zero();        // the fused pose the controller got
  Vector6 controlled = Vector6::Zero();      // what P and I acted on (the estimate with §7.1 on)
  Vector6 truth = Vector6::Zero();
  Vector6 effort = Vector6::Zero();          // P + I + D + feed-forward, global, N and N*m
  Vector6 feedforward = Vector6::Zero();
  Vector6 magnetic_wrench = Vector6::Zero();  // what the coils truly exert, global, about the centre of mass
  int active_coils = 0;
  double max_current_a = 0;
  int saturated_coils = 0;
  double supply_current_a = 0;               // the largest draw on any supply
  uint8_t controller_state = 0;
  bool touching = false;
};

using Samples = std::vector<Sample>;

// The mover's touches of the cover sheet while the controller levitates it, from the plant's truth once per
// controller period: a scrape the z loop lifts it off again, or, if it lasts, a landing.
struct ContactRecord {
  int touches = 0;          // separate episodes
  double total_s = 0;       // time in contact, all episodes
  double longest_s = 0;
  double ongoing_s = 0;     // the episode going on now; 0 when clear
  double min_clearance_m = std::numeric_limits<double>::infinity();  // the lowest point above the sheet
};

struct ClosedLoopOptions {
  uint64_t seed = 1;
  bool run_self_test = true;  // the amplifier test of §3.4.1 in start_up()
};

class ClosedLoop {
 public:
  // `inst` validated; `models` from mf::plant::load_plant_models. Throws std::runtime_error on a setup that cannot
  // run (as the services would refuse to start).
  ClosedLoop(const mf::config::Installation& inst, std::shared_ptr<const mf::plant::PlantModels> models,
             const mf::magnetics::HarmonicModel& model, const ClosedLoopOptions& options = {});
  ~ClosedLoop();

  // What `./magfloor up` does (common/control/startup_sequence): self-test, drives, lift-off, integrators on.
  // Returns "" once levitating with the integrators on, else why not.
  std::string start_up(double timeout_s = 20);

  void step();  // one controller period
  void run_for(double seconds);

  double time_s() const { return static_cast<double>(now_ns_) * 1e-9; }
  int64_t now_ns() const { return now_ns_; }
  mf::planner::Planner& planner() { return planner_; }
  mf::control::Controller& controller() { return controller_; }
  mf::plant::Plant& plant() { return *plant_; }
  const mf::config::Installation& installation() const { return inst_; }
  const std::vector<Sample>& samples() const { return samples_; }
  void set_recording(bool on) { recording_ = on; }
  void clear_samples() { samples_.clear(); }
  const ContactRecord& contacts() const { return contacts_; }
  void clear_contacts() { contacts_ = ContactRecord{}; }
  bool supply_tripped() const;
  int section_count() const { return static_cast<int>(sections_.size()); }

 private:
  struct Section;
  void controller_cycle();
  void fieldbus_cycle();
  void apply_currents();
  void sense();
  void record();
  void count_contact();

  mf::config::Installation inst_;
  std::shared_ptr<const mf::plant::PlantModels> models_;
  const mf::magnetics::HarmonicModel& model_;
  mf::stator::CoilMap map_;
  std::unique_ptr<mf::plant::Plant> plant_;
  std::optional<mf::plant::CameraModel> camera_;
  std::optional<mf::plant::LaserModel> laser_;
  std::array<double, 8> laser_offsets_m_{};
  mf::sensing::PoseFusion fusion_;
  mf::planner::Planner planner_;
  mf::control::Controller controller_;
  std::vector<std::unique_ptr<Section>> sections_;
  std::vector<int> slot_of_id_;
  uint16_t mover_id_ = 0;
  std::string mover_name_;
  int64_t now_ns_ = 0;
  int64_t step_ns_ = 100'000;
  int plant_steps_per_cycle_ = 10;
  int plant_steps_per_fieldbus_ = 5;
  static constexpr int kCurrentRiseSteps = 2;  // 0.2 ms at 10 kHz
  bool run_self_test_ = true;
  std::string self_test_why_;
  mf::control::ControllerInputs controller_in_;
  mf::planner::PlannerInputs planner_in_;
  int64_t last_pose_ns_ = 0;
  mf::sensing::ViconFrame vicon_, decoded_;
  mf::msg::CameraFrame camera_msg_;
  mf::msg::LaserFrame laser_msg_;
  mf::msg::MoverPose pose_msg_;
  bool have_pose_ = false, new_pose_ = false;
  mf::msg::Reference reference_msg_;
  std::array<uint8_t, 1024> datagram_{};
  bool recording_ = true;
  std::vector<Sample> samples_;
  ContactRecord contacts_;
};

}  // namespace mf::harness
