#pragma once
// Every topic of the contract: its name and the XML QoS profiles its writers and readers are made from.
// deploy/topics.textproto lists the same topics with writer, readers and rate; a test checks both agree.
#include <array>
#include <string_view>

namespace mf::dds {

struct TopicSpec {
  std::string_view name;
  std::string_view writer_profile;
  std::string_view reader_profile;
  // A stream: a 1 kHz best-effort topic of the control loop. Its readers take it on the process's stream port, over
  // shared memory only on one host (Participant::create_reader), and its profiles carry no DDS deadline: Fast DDS
  // 2.9 re-arms a deadline timer on its event thread for every sample written and read (a wake-up each), so the
  // consumer's own loop counts the deadline of deploy/topics.textproto instead, in loop time.
  bool stream = false;
  // s; the stream's deadline (deploy/topics.textproto): one miss per period without a sample, counted by the
  // reader (Reader::check_deadline) and reported on mf/events. 0: none.
  double deadline_s = 0;
};

inline constexpr TopicSpec kCameraTopic{"mf/sensor/camera", "mf.sensor.camera.writer", "mf.sensor.camera.reader", true, 0.005};
inline constexpr TopicSpec kLaserTopic{"mf/sensor/laser", "mf.sensor.laser.writer", "mf.sensor.laser.reader", true, 0.010};
inline constexpr TopicSpec kPoseTopic{"mf/pose", "mf.pose.writer", "mf.pose.reader", true, 0.010};
inline constexpr TopicSpec kSimTruthTopic{"mf/sim/truth", "mf.sim.truth.writer", "mf.sim.truth.reader", true};
inline constexpr TopicSpec kReferenceTopic{"mf/reference", "mf.reference.writer", "mf.reference.reader", true, 0.05};
inline constexpr TopicSpec kPlannerStateTopic{"mf/planner/state", "mf.planner.state.writer", "mf.planner.state.reader"};
inline constexpr TopicSpec kCoilTargetsTopic{"mf/coil_targets", "mf.coil_targets.writer", "mf.coil_targets.reader", true, 0.005};
inline constexpr TopicSpec kCoilFeedbackTopic{"mf/coil_feedback", "mf.coil_feedback.writer", "mf.coil_feedback.reader", true, 0.005};
inline constexpr TopicSpec kControllerStatusTopic{"mf/controller/status", "mf.controller.status.writer",
                                                  "mf.controller.status.reader", true, 0.020};
inline constexpr TopicSpec kControllerStateTopic{"mf/controller/state", "mf.controller.state.writer",
                                                 "mf.controller.state.reader"};
inline constexpr TopicSpec kCommandTopic{"mf/command", "mf.command.writer", "mf.command.reader"};
inline constexpr TopicSpec kCommandReplyTopic{"mf/command/reply", "mf.command.reply.writer", "mf.command.reply.reader"};
inline constexpr TopicSpec kConfigTopic{"mf/config", "mf.config.writer", "mf.config.reader"};
inline constexpr TopicSpec kEventsTopic{"mf/events", "mf.events.writer", "mf.events.reader"};
inline constexpr TopicSpec kServiceStateTopic{"mf/service/state", "mf.service.state.writer", "mf.service.state.reader"};
inline constexpr TopicSpec kLoopReportTopic{"mf/service/loop", "mf.service.loop.writer", "mf.service.loop.reader"};
inline constexpr TopicSpec kInstallationTopic{"mf/system/installation", "mf.system.installation.writer",
                                              "mf.system.installation.reader"};

inline constexpr std::array kAllTopics{kCameraTopic,       kLaserTopic,       kPoseTopic,         kSimTruthTopic,
                                       kReferenceTopic,    kPlannerStateTopic, kCoilTargetsTopic, kCoilFeedbackTopic, kControllerStatusTopic,
                                       kControllerStateTopic,
                                       kCommandTopic,      kCommandReplyTopic, kConfigTopic,      kEventsTopic,
                                       kServiceStateTopic, kLoopReportTopic, kInstallationTopic};

}  // namespace mf::dds
