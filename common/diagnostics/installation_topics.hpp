#pragma once
// What the topics of deploy/topics.textproto should look like on one installation: a sensor gateway it does not
// run writes nothing (a camera floor has no mf/sensor/laser: no "NO WRITER" for it), and the sensor and pose rates
// are its own (the camera's frame rate, a laser rig's 500 Hz; the pose at the rate of its one sensor).
// For the spy's health, from the installation the supervisor announces. DDS-free.
#include <map>
#include <set>
#include <string>

#include "common/config/magfloor_config.pb.h"

namespace mf::diagnostics {

struct InstallationTopics {
  std::set<std::string> absent_writers;   // writer roles of the table the installation does not run
  std::map<std::string, double> rate_hz;  // topic -> its rate on this installation
};

InstallationTopics installation_topics(const mf::config::Installation& inst);

}  // namespace mf::diagnostics
