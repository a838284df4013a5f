#include "common/dds/peer_log.hpp"

#include <sstream>

#include <spdlog/spdlog.h>

#include "common/dds/dds_vendor.hpp"

namespace mf::dds {

namespace rtps = eprosima::fastrtps::rtps;

void PeerLog::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) {
  std::ostringstream prefix;
  prefix << info.info.m_guid.guidPrefix;
  const std::string name = info.info.m_participantName.to_string();
  std::lock_guard lock(mutex_);
  if (info.status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT) {
    lost_.insert(prefix.str());
    // Another vendor's participant that leaves is dropped so too: Fast DDS 2.9 does not read its farewell
    // (fastdds_log.cpp), so the line names the vendor.
    spdlog::warn("{}: lost participant {} ({}, {}): nothing from it within its lease", self_,
                 name.empty() ? "(unnamed)" : name, prefix.str(),
                 dds_vendor_name(info.info.m_VendorId[0], info.info.m_VendorId[1]));
  } else if (info.status == rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT && lost_.erase(prefix.str())) {
    spdlog::info("{}: participant {} ({}) is back", self_, name, prefix.str());
  }
}

void PeerLog::onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant*,
                                          rtps::ParticipantAuthenticationInfo&& info) {
  if (info.status != rtps::ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT) return;
  std::ostringstream guid;
  guid << info.guid.guidPrefix;
  const std::string text = "DDS Security refused participant " + guid.str() +
                           ": its identity or its permissions did not verify against this floor's CAs";
  spdlog::error("{}: {}", self_, text);
  if (EventSink* events = events_.load())
    events->post({EventSeverity::kError, EventKind::kSecurity, "", text, 1, -1, -1, 0});
}

}  // namespace mf::dds
