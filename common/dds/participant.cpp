#include "common/dds/participant.hpp"

#include <cstdlib>
#include <mutex>
#include <set>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastrtps/utils/IPLocator.h>

#include "common/dds/section_filter.hpp"
#include "common/dds/type_objects.hpp"

#ifndef MAGFLOOR_SOURCE_ROOT
#define MAGFLOOR_SOURCE_ROOT "."
#endif

namespace mf::dds {
namespace fdds = eprosima::fastdds::dds;

std::string default_qos_file() {
  if (const char* env = std::getenv("MAGFLOOR_QOS_FILE"); env && *env) return env;
  return std::string(MAGFLOOR_SOURCE_ROOT) + "/deploy/qos/magfloor_qos.xml";
}

void load_qos_profiles(const std::string& file) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard lock(mutex);
  if (loaded.count(file)) return;
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK)
    throw DdsError("QoS profiles file " + file + " could not be loaded (missing or not valid Fast DDS XML)");
  loaded.insert(file);
}

namespace {

// Fast DDS's well-known default server prefix (what `fast-discovery-server -i 0` uses).
constexpr const char* kDefaultServerPrefix = "44.53.00.5f.45.50.52.4f.53.49.4d.41";

void make_discovery_client(fdds::DomainParticipantQos& qos, const std::string& server) {
  const auto colon = server.rfind(':');
  if (colon == std::string::npos) throw DdsError("discovery server '" + server + "' is not ip:port");
  const std::string ip = server.substr(0, colon);
  const int port = std::atoi(server.c_str() + colon + 1);
  if (port <= 0 || port > 65535) throw DdsError("discovery server '" + server + "' has no valid port");
  eprosima::fastrtps::rtps::RemoteServerAttributes remote;
  remote.ReadguidPrefix(kDefaultServerPrefix);
  eprosima::fastrtps::rtps::Locator_t locator;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(locator, ip);
  locator.port = static_cast<uint32_t>(port);
  remote.metatrafficUnicastLocatorList.push_back(locator);
  auto& discovery = qos.wire_protocol().builtin.discovery_config;
  discovery.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT;
  discovery.m_DiscoveryServers.clear();
  discovery.m_DiscoveryServers.push_back(remote);
}

}  // namespace

Participant::Participant(const ParticipantOptions& options) : name_(options.name), domain_id_(options.domain_id) {
  register_type_objects();
  const std::string file = options.qos_file.empty() ? default_qos_file() : options.qos_file;
  load_qos_profiles(file);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  // Fetch the profile first, then override what this process sets (never the other way round).
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.profile, qos) != ReturnCode_t::RETCODE_OK)
    throw DdsError("participant profile '" + options.profile + "' is not in " + file);
  if (!options.name.empty()) qos.name(options.name);
  if (!options.discovery_server.empty()) make_discovery_client(qos, options.discovery_server);
  // Writers announce TypeInformation; the type lookup service answers for the full types, so that a spy resolves
  // any writer's type, nested types included (DESIGN.md, Fast DDS notes). A participant that watches discovery
  // (the spy's) also asks.
  qos.wire_protocol().builtin.typelookup_config.use_server = true;
  qos.wire_protocol().builtin.typelookup_config.use_client = options.listener != nullptr;
  participant_ = factory->create_participant(options.domain_id, qos, options.listener, fdds::StatusMask::none());
  if (!participant_)
    throw DdsError("could not create a DDS participant on domain " + std::to_string(options.domain_id) +
                   " with profile '" + options.profile + "'");
  participant_->register_content_filter_factory(kSectionFilterClass, &section_filter_factory());
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw DdsError("could not create a publisher or subscriber");
}

Participant::~Participant() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  participant_->unregister_content_filter_factory(kSectionFilterClass);
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* Participant::make_topic(const std::string& name, fdds::TypeSupport& type) {
  // Announce the type by its TypeInformation only, not by a TypeObject in discovery: Fast DDS 2.9 builds a
  // DynamicType from a discovered TypeObject in its discovery thread, and crashes there on an array of a struct it
  // does not know (TypeObjectFactory::get_array_identifier). A spy asks the type lookup service instead.
  type->auto_fill_type_object(false);
  type->auto_fill_type_information(true);
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK &&
      participant_->find_type(type.get_type_name()).empty())
    throw DdsError("could not register type " + type.get_type_name());
  fdds::Topic* topic = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!topic) throw DdsError("could not create topic " + name);
  topics_[name] = topic;
  return topic;
}

fdds::ContentFilteredTopic* Participant::filtered_topic(fdds::Topic* related, const std::string& filter_name,
                                                        const std::string& expression,
                                                        const std::vector<std::string>& parameters,
                                                        const std::string& filter_class) {
  if (auto it = filtered_.find(filter_name); it != filtered_.end()) return it->second;
  fdds::ContentFilteredTopic* cft =
      filter_class.empty()
          ? participant_->create_contentfilteredtopic(filter_name, related, expression, parameters)
          : participant_->create_contentfilteredtopic(filter_name, related, expression, parameters, filter_class.c_str());
  if (!cft) throw DdsError("could not create content filter '" + expression + "' on " + related->get_name());
  filtered_[filter_name] = cft;
  return cft;
}

}  // namespace mf::dds
