#pragma once
// What a participant has discovered of its domain: participants (name, GUID, host, process), writers and readers
// (topic, type, QoS), and the types their writers announced, kept as DynamicTypes so that any sample can be
// printed. Discovery callbacks only record; the spy's and recorder's threads query.
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/common/Time_t.h>
#include <fastrtps/types/DynamicTypePtr.h>
#include <fastrtps/types/TypeObject.h>

#include "common/diagnostics/qos_match.hpp"

namespace mf::introspection {

struct ParticipantEntry {
  std::string guid_prefix;
  std::string name;
  std::string host;     // fastdds.physical_data.host
  std::string process;  // fastdds.physical_data.process (the pid)
  std::string user;
  std::string address;  // first unicast metatraffic locator
  std::string vendor;   // its DDS implementation, from the vendor id it announced (common/dds/dds_vendor.hpp)
};

// A QoS period in seconds; 0 for an infinite one (no deadline).
inline double period_s(const eprosima::fastrtps::Duration_t& period) {
  return period == eprosima::fastrtps::c_TimeInfinite ? 0 : static_cast<double>(period.to_ns()) * 1e-9;
}

struct EndpointEntry {
  std::string guid;
  std::string participant_guid_prefix;
  std::string topic;
  std::string type_name;
  diagnostics::EndpointQos qos;  // what matching depends on (common/diagnostics/qos_match.hpp)
  bool has_type_object = false;  // its discovery data carried a complete TypeObject or TypeInformation
  int64_t first_seen_ns = 0;     // monotonic clock
};

// kDiscovered: resolved from the writer's announcement through the type lookup service. kCompiledInAnnounced: the
// writer announced a type identifier (a hash of the whole type) that this program has compiled in, so it is that
// type exactly. kCompiledIn: the writer announced nothing; this program's type of that name is assumed.
enum class TypeSource { kDiscovered, kCompiledInAnnounced, kCompiledIn };
const char* type_source_name(TypeSource source);

struct TypeEntry {
  eprosima::fastrtps::types::DynamicType_ptr type;
  TypeSource source = TypeSource::kDiscovered;
};

struct TopicSummary {
  std::string name;
  std::string type_name;
  int writers = 0;
  int readers = 0;
  bool type_discovered = false;  // a writer's announced type is known
};

struct Mismatch {
  EndpointEntry writer, reader;
  std::vector<std::string> reasons;
};

class DomainGraph : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  // Endpoints of this participant itself are left out of every listing.
  void set_self(const std::string& guid_prefix);

  std::vector<ParticipantEntry> participants() const;
  std::vector<EndpointEntry> writers() const;
  std::vector<EndpointEntry> readers() const;
  std::vector<TopicSummary> topics() const;
  // Every writer and reader of one topic whose QoS do not match, with the reasons (foreign writers among them).
  std::vector<Mismatch> mismatches() const;
  std::vector<EndpointEntry> writers_of(const std::string& topic) const;
  std::optional<ParticipantEntry> participant(const std::string& guid_prefix) const;

  // The type a writer announced, or else the one compiled into this program (the project's IDL), or nothing.
  std::optional<TypeEntry> type(const std::string& type_name) const;
  // Asks the writers of types announced only by TypeInformation for them (the type lookup service). Call from
  // a thread of the caller's, never from a discovery callback.
  void resolve_pending(eprosima::fastdds::dds::DomainParticipant* participant);

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;
  void on_type_discovery(eprosima::fastdds::dds::DomainParticipant*, const eprosima::fastrtps::rtps::SampleIdentity&,
                         const eprosima::fastrtps::string_255& topic,
                         const eprosima::fastrtps::types::TypeIdentifier* identifier,
                         const eprosima::fastrtps::types::TypeObject* object,
                         eprosima::fastrtps::types::DynamicType_ptr dyn_type) override;
  void on_type_information_received(eprosima::fastdds::dds::DomainParticipant* participant,
                                    const eprosima::fastrtps::string_255 topic_name,
                                    const eprosima::fastrtps::string_255 type_name,
                                    const eprosima::fastrtps::types::TypeInformation& type_information) override;

 private:
  bool is_self(const std::string& guid_prefix) const { return !self_.empty() && guid_prefix == self_; }
  std::vector<EndpointEntry> endpoints(const std::map<std::string, EndpointEntry>& all) const;
  void update_endpoint(std::map<std::string, EndpointEntry>& all, EndpointEntry e, bool removed);

  mutable std::mutex mutex_;
  std::string self_;
  std::map<std::string, ParticipantEntry> participants_;  // by GUID prefix
  std::map<std::string, EndpointEntry> writers_;          // by GUID
  std::map<std::string, EndpointEntry> readers_;
  std::map<std::string, eprosima::fastrtps::types::DynamicType_ptr> discovered_;  // by type name
  mutable std::map<std::string, eprosima::fastrtps::types::DynamicType_ptr> compiled_;
  std::set<std::string> matches_compiled_;  // announced identifiers this program has compiled in
  std::map<std::string, eprosima::fastrtps::types::TypeInformation> pending_;  // to ask the type lookup service for
  std::set<std::string> requested_;
};

}  // namespace mf::introspection
