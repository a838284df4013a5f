#pragma once
// Every topic of the contract with its generated type, for tests that walk the whole contract.
#include "coilsPubSubTypes.h"
#include "commandPubSubTypes.h"
#include "common/dds/topics.hpp"
#include "controllerPubSubTypes.h"
#include "posePubSubTypes.h"
#include "referencePubSubTypes.h"
#include "sensorPubSubTypes.h"
#include "systemPubSubTypes.h"

namespace mf::testing {

// Calls f.template operator()<PubSubT>(spec) for every topic.
template <class F>
void for_each_topic(F&& f) {
  using namespace mf::msg;
  namespace d = mf::dds;
  f.template operator()<CameraFramePubSubType>(d::kCameraTopic);
  f.template operator()<LaserFramePubSubType>(d::kLaserTopic);
  f.template operator()<MoverPosePubSubType>(d::kPoseTopic);
  f.template operator()<SimTruthPubSubType>(d::kSimTruthTopic);
  f.template operator()<ReferencePubSubType>(d::kReferenceTopic);
  f.template operator()<PlannerStatePubSubType>(d::kPlannerStateTopic);
  f.template operator()<CoilTargetsPubSubType>(d::kCoilTargetsTopic);
  f.template operator()<CoilFeedbackPubSubType>(d::kCoilFeedbackTopic);
  f.template operator()<ControllerStatusPubSubType>(d::kControllerStatusTopic);
  f.template operator()<ControllerStatePubSubType>(d::kControllerStateTopic);
  f.template operator()<CommandPubSubType>(d::kCommandTopic);
  f.template operator()<CommandReplyPubSubType>(d::kCommandReplyTopic);
  f.template operator()<ConfigUpdatePubSubType>(d::kConfigTopic);
  f.template operator()<EventPubSubType>(d::kEventsTopic);
  f.template operator()<ServiceStatePubSubType>(d::kServiceStateTopic);
  f.template operator()<LoopReportPubSubType>(d::kLoopReportTopic);
  f.template operator()<InstallationInfoPubSubType>(d::kInstallationTopic);
}

// The topic a peer echoes a sample back on.
inline mf::dds::TopicSpec echo_of(const mf::dds::TopicSpec& spec, std::string& storage) {
  storage = std::string(spec.name) + "/echo";
  return {storage, spec.writer_profile, spec.reader_profile, spec.stream, spec.deadline_s};
}

}  // namespace mf::testing
