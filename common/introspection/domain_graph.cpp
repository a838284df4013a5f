#include "common/introspection/domain_graph.hpp"

#include <set>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>
#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/TypeObjectFactory.h>
#include <fastrtps/utils/IPLocator.h>

#include "common/dds/clock.hpp"
#include "common/dds/dds_vendor.hpp"
#include "common/introspection/endpoint_qos.hpp"
#include "common/introspection/id_text.hpp"

namespace mf::introspection {
namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
namespace ft = eprosima::fastrtps::types;

namespace {

template <class ProxyData>
EndpointEntry endpoint(const ProxyData& d) {
  EndpointEntry e;
  e.guid = id_text(d.guid());
  e.participant_guid_prefix = id_text(d.guid().guidPrefix);
  e.topic = d.topicName().to_string();
  e.type_name = d.typeName().to_string();
  e.qos = endpoint_qos(d.m_qos);
  e.first_seen_ns = dds::monotonic_ns();
  e.has_type_object = (d.has_type() && d.type().m_type_object._d() == ft::EK_COMPLETE) ||
                      (d.has_type_information() && d.type_information().assigned());
  return e;
}

// A changed QoS keeps the time the endpoint was first seen.
void remember(std::map<std::string, EndpointEntry>& all, EndpointEntry e) {
  if (auto it = all.find(e.guid); it != all.end()) e.first_seen_ns = it->second.first_seen_ns;
  all[e.guid] = std::move(e);
}

}  // namespace

const char* type_source_name(TypeSource source) {
  switch (source) {
    case TypeSource::kDiscovered: return "discovered";
    case TypeSource::kCompiledInAnnounced: return "compiled-in, as announced";
    case TypeSource::kCompiledIn: return "compiled-in";
  }
  return "?";
}

void DomainGraph::set_self(const std::string& guid_prefix) {
  std::lock_guard lock(mutex_);
  self_ = guid_prefix;
}

void DomainGraph::on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) {
  const std::string prefix = id_text(info.info.m_guid.guidPrefix);
  std::lock_guard lock(mutex_);
  if (info.status == rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT ||
      info.status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT) {
    participants_.erase(prefix);
    for (auto* all : {&writers_, &readers_})
      for (auto it = all->begin(); it != all->end();)
        it = it->second.participant_guid_prefix == prefix ? all->erase(it) : std::next(it);
    return;
  }
  ParticipantEntry& p = participants_[prefix];
  p.guid_prefix = prefix;
  p.name = info.info.m_participantName.to_string();
  p.vendor = dds::dds_vendor_name(info.info.m_VendorId[0], info.info.m_VendorId[1]);
  for (const auto& property : info.info.m_properties) {
    const std::string key = property.first();
    if (key == fdds::parameter_policy_physical_data_host) p.host = property.second();
    else if (key == fdds::parameter_policy_physical_data_process) p.process = property.second();
    else if (key == fdds::parameter_policy_physical_data_user) p.user = property.second();
  }
  for (const auto& locator : info.info.metatraffic_locators.unicast) {
    if (locator.kind == LOCATOR_KIND_UDPv4) {
      p.address = rtps::IPLocator::ip_to_string(locator) + ":" + std::to_string(locator.port);
      break;
    }
  }
}

void DomainGraph::update_endpoint(std::map<std::string, EndpointEntry>& all, EndpointEntry e, bool removed) {
  std::lock_guard lock(mutex_);
  if (removed) all.erase(e.guid);
  else remember(all, std::move(e));
}

void DomainGraph::on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) {
  update_endpoint(writers_, endpoint(info.info), info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER);
}

void DomainGraph::on_subscriber_discovery(fdds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) {
  update_endpoint(readers_, endpoint(info.info), info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER);
}

void DomainGraph::on_type_discovery(fdds::DomainParticipant*, const rtps::SampleIdentity&,
                                    const eprosima::fastrtps::string_255&, const ft::TypeIdentifier*,
                                    const ft::TypeObject*, ft::DynamicType_ptr dyn_type) {
  if (!dyn_type) return;
  std::lock_guard lock(mutex_);
  discovered_.try_emplace(dyn_type->get_name(), dyn_type);
}

void DomainGraph::on_type_information_received(fdds::DomainParticipant*, const eprosima::fastrtps::string_255,
                                               const eprosima::fastrtps::string_255 type_name,
                                               const ft::TypeInformation& type_information) {
  const std::string name = type_name.to_string();
  std::lock_guard lock(mutex_);
  if (discovered_.count(name) || matches_compiled_.count(name) || requested_.count(name)) return;
  // The identifier is a hash of the whole type: if this program has compiled in the same one, it is that type.
  const ft::TypeIdentifier* local = ft::TypeObjectFactory::get_instance()->get_type_identifier(name, true);
  if (local && *local == type_information.complete().typeid_with_size().type_id()) {
    matches_compiled_.insert(name);
    return;
  }
  pending_[name] = type_information;  // asked for off this (discovery) thread, in resolve_pending
}

void DomainGraph::resolve_pending(fdds::DomainParticipant* participant) {
  std::map<std::string, ft::TypeInformation> pending;
  {
    std::lock_guard lock(mutex_);
    pending.swap(pending_);
    for (const auto& [name, info] : pending) requested_.insert(name);
  }
  for (const auto& [name, info] : pending) {
    if (!participant->find_type(name).empty()) continue;
    // The type lookup service asks the writer for the type and the types it nests; the answer comes here.
    std::function<void(const std::string&, const ft::DynamicType_ptr)> callback =
        [this](const std::string& n, const ft::DynamicType_ptr type) {
          if (!type) return;
          std::lock_guard lock(mutex_);
          discovered_.try_emplace(n, type);
        };
    participant->register_remote_type(info, name, callback);
  }
}

std::vector<ParticipantEntry> DomainGraph::participants() const {
  std::lock_guard lock(mutex_);
  std::vector<ParticipantEntry> out;
  for (const auto& [prefix, p] : participants_)
    if (!is_self(prefix)) out.push_back(p);
  return out;
}

std::optional<ParticipantEntry> DomainGraph::participant(const std::string& guid_prefix) const {
  std::lock_guard lock(mutex_);
  auto it = participants_.find(guid_prefix);
  if (it == participants_.end()) return std::nullopt;
  return it->second;
}

std::vector<EndpointEntry> DomainGraph::endpoints(const std::map<std::string, EndpointEntry>& all) const {
  std::vector<EndpointEntry> out;
  for (const auto& [guid, e] : all)
    if (!is_self(e.participant_guid_prefix)) out.push_back(e);
  return out;
}

std::vector<EndpointEntry> DomainGraph::writers() const {
  std::lock_guard lock(mutex_);
  return endpoints(writers_);
}

std::vector<EndpointEntry> DomainGraph::readers() const {
  std::lock_guard lock(mutex_);
  return endpoints(readers_);
}

std::vector<EndpointEntry> DomainGraph::writers_of(const std::string& topic) const {
  std::vector<EndpointEntry> out;
  for (EndpointEntry& e : writers())
    if (e.topic == topic) out.push_back(std::move(e));
  return out;
}

std::vector<TopicSummary> DomainGraph::topics() const {
  std::lock_guard lock(mutex_);
  std::map<std::string, TopicSummary> by_name;
  auto add = [&](const EndpointEntry& e, bool writer) {
    if (is_self(e.participant_guid_prefix)) return;
    TopicSummary& t = by_name[e.topic];
    t.name = e.topic;
    if (t.type_name.empty() || writer) t.type_name = e.type_name;
    (writer ? t.writers : t.readers) += 1;
  };
  for (const auto& [g, e] : writers_) add(e, true);
  for (const auto& [g, e] : readers_) add(e, false);
  std::vector<TopicSummary> out;
  for (auto& [name, t] : by_name) {
    t.type_discovered = discovered_.count(t.type_name) > 0 || matches_compiled_.count(t.type_name) > 0;
    out.push_back(std::move(t));
  }
  return out;
}

std::vector<Mismatch> DomainGraph::mismatches() const {
  std::lock_guard lock(mutex_);
  std::vector<Mismatch> out;
  for (const auto& [wg, w] : writers_) {
    for (const auto& [rg, r] : readers_) {
      if (w.topic != r.topic || is_self(w.participant_guid_prefix) || is_self(r.participant_guid_prefix)) continue;
      auto reasons = diagnostics::qos_mismatches(w.qos, r.qos);
      if (!reasons.empty()) out.push_back({w, r, std::move(reasons)});
    }
  }
  return out;
}

std::optional<TypeEntry> DomainGraph::type(const std::string& type_name) const {
  std::lock_guard lock(mutex_);
  if (auto it = discovered_.find(type_name); it != discovered_.end()) return TypeEntry{it->second, TypeSource::kDiscovered};
  const TypeSource compiled_source =
      matches_compiled_.count(type_name) ? TypeSource::kCompiledInAnnounced : TypeSource::kCompiledIn;
  if (auto it = compiled_.find(type_name); it != compiled_.end()) return TypeEntry{it->second, compiled_source};
  // The project's own types are in this process's type object factory (common/dds/type_objects.hpp).
  auto* factory = ft::TypeObjectFactory::get_instance();
  const ft::TypeIdentifier* id = factory->get_type_identifier(type_name, true);
  const ft::TypeObject* object = id ? factory->get_type_object(type_name, true) : nullptr;
  if (!object) return std::nullopt;
  ft::DynamicType_ptr built = factory->build_dynamic_type(type_name, id, object);
  if (!built) return std::nullopt;
  compiled_[type_name] = built;
  return TypeEntry{built, compiled_source};
}

}  // namespace mf::introspection
