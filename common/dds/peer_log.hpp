#pragma once
// What a service's participant says of its peers: a peer lost to its lease (a cut cable, a killed process) and a
// lost peer found again, so that a log read after a network outage tells who lost whom and when; and, with DDS
// Security on, a peer the plugins refused (its identity or its permissions did not verify), on mf/events too.
#include <atomic>
#include <mutex>
#include <set>
#include <string>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "common/dds/event_sink.hpp"

namespace mf::dds {

class PeerLog : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  explicit PeerLog(std::string self) : self_(std::move(self)) {}
  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;
  // Where refusals go besides the log (the service's events); null: the log alone. Not owned.
  void set_events(EventSink* events) { events_.store(events); }

 private:
  std::string self_;
  std::atomic<EventSink*> events_{nullptr};
  std::mutex mutex_;
  std::set<std::string> lost_;  // GUID prefixes dropped by lease and not seen since
};

}  // namespace mf::dds
