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
};

inline constexpr TopicSpec kCameraTopic{"mf/sensor/camera", "mf.sensor.camera.writer", "mf.sensor.camera.reader"};
inline constexpr TopicSpec kLaserTopic{"mf/sensor/laser", "mf.sensor.laser.writer", "mf.sensor.laser.reader"};
inline constexpr TopicSpec kPoseTopic{"mf/pose", "mf.pose.writer", "mf.pose.reader"};
inline constexpr TopicSpec kSimTruthTopic{"mf/sim/truth", "mf.sim.truth.writer", "mf.sim.truth.reader"};
inline constexpr TopicSpec kReferenceTopic{"mf/reference", "mf.reference.writer", "mf.reference.reader"};
inline constexpr TopicSpec kPlannerStateTopic{"mf/planner/state", "mf.planner.state.writer", "mf.planner.state.reader"};
inline constexpr TopicSpec kCoilTargetsTopic{"mf/coil_targets", "mf.coil_targets.writer", "mf.coil_targets.reader"};
inline constexpr TopicSpec kCoilFeedbackTopic{"mf/coil_feedback", "mf.coil_feedback.writer", "mf.coil_feedback.reader"};
inline constexpr TopicSpec kControllerStatusTopic{"mf/controller/status", "mf.controller.status.writer",
                                                  "mf.controller.status.reader"};
inline constexpr TopicSpec kCommandTopic{"mf/command", "mf.command.writer", "mf.command.reader"};
inline constexpr TopicSpec kCommandReplyTopic{"mf/command/reply", "mf.command.reply.writer", "mf.command.reply.reader"};
inline constexpr TopicSpec kConfigTopic{"mf/config", "mf.config.writer", "mf.config.reader"};
inline constexpr TopicSpec kEventsTopic{"mf/events", "mf.events.writer", "mf.events.reader"};
inline constexpr TopicSpec kServiceStateTopic{"mf/service/state", "mf.service.state.writer", "mf.service.state.reader"};
inline constexpr TopicSpec kInstallationTopic{"mf/system/installation", "mf.system.installation.writer",
                                              "mf.system.installation.reader"};

inline constexpr std::array kAllTopics{kCameraTopic,       kLaserTopic,       kPoseTopic,         kSimTruthTopic,
                                       kReferenceTopic,    kPlannerStateTopic, kCoilTargetsTopic, kCoilFeedbackTopic, kControllerStatusTopic,
                                       kCommandTopic,      kCommandReplyTopic, kConfigTopic,      kEventsTopic,
                                       kServiceStateTopic, kInstallationTopic};

}  // namespace mf::dds
