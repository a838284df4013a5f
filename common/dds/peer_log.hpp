#pragma once
// What a service's participant says of its peers: a peer lost to its lease (a cut cable, a killed process) and a
// lost peer found again, so that a log read after a network outage tells who lost whom and when.
#include <mutex>
#include <set>
#include <string>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

namespace mf::dds {

class PeerLog : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  explicit PeerLog(std::string self) : self_(std::move(self)) {}
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;

 private:
  std::string self_;
  std::mutex mutex_;
  std::set<std::string> lost_;  // GUID prefixes dropped by lease and not seen since
};

}  // namespace mf::dds
