#include "common/dds/participant.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <ctime>
#include <filesystem>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <set>

#include <spdlog/spdlog.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/attributes/PropertyPolicy.h>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/TransportInterface.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "common/dds/section_filter.hpp"
#include "common/launch/shm_ports.hpp"
#include "common/realtime/thread_policy.hpp"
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

void use_tool_identity(ParticipantOptions& options, const std::string& role) {
  const char* dir = std::getenv("MAGFLOOR_SECURITY_DIR");
  if (!dir || !*dir) return;
  const char* identity = std::getenv("MAGFLOOR_IDENTITY");
  options.security_dir = dir;
  options.identity = identity && *identity ? identity : role;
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

// On one host every unicast locator of a participant is a shared-memory port of its own, numbered by its process
// (common/launch/shm_ports.hpp): not used again by the next process. Fast DDS 2.9 keeps every port it once wrote
// to open, and once its watchdog has marked a dead peer's port "not ok" it drops everything sent to that number,
// so a client that took a killed one's port number would hear nothing (upstream reopens such ports from 2.10 on).
using mf::launch::kMetatrafficPort;
using mf::launch::kStreamPort;
using mf::launch::kUserPort;
constexpr int kStreamPortAttempts = 4;

eprosima::fastrtps::rtps::Locator_t shared_memory_locator(uint32_t port) {
  // The transport makes its own locator: it carries this host's id, which Fast DDS derives from the interfaces.
  eprosima::fastdds::rtps::SharedMemTransportDescriptor descriptor;
  std::unique_ptr<eprosima::fastdds::rtps::TransportInterface> transport(descriptor.create_transport());
  eprosima::fastdds::rtps::LocatorList list;
  transport->getDefaultUnicastLocators(list, port);
  return *list.begin();
}

bool has_udp_transport(const fdds::DomainParticipantQos& qos) {
  if (qos.transport().use_builtin_transports) return true;
  return std::any_of(qos.transport().user_transports.begin(), qos.transport().user_transports.end(), [](const auto& t) {
    return std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t) != nullptr;
  });
}

eprosima::fastrtps::rtps::Locator_t udp_any_locator() {
  eprosima::fastrtps::rtps::Locator_t any;  // 0.0.0.0: the profile's interfaces; port 0: Fast DDS numbers it
  any.kind = LOCATOR_KIND_UDPv4;
  return any;
}

// Discovery's multicast (the participant announcements) on UDP: 239.255.0.1, port filled in by domain (7400 + 250 d).
void announce_on_udp_multicast(fdds::DomainParticipantQos& qos) {
  auto& multicast_list = qos.wire_protocol().builtin.metatrafficMulticastLocatorList;
  multicast_list.clear();
  eprosima::fastrtps::rtps::Locator_t multicast;
  multicast.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(multicast, 239, 255, 0, 1);
  multicast.port = 0;
  multicast_list.push_back(multicast);
}

// Discovery's unicast and the user data on one host: a service's on shared-memory ports of its own (above, `block`),
// each with a UDP port beside it for the tools; a tool's (no block: it has no shared memory, ParticipantOptions::tool)
// on UDP alone. Fast DDS sends every message once over each transport a locator list names, so between services the
// low-rate traffic goes twice; the 1 kHz streams do not: their readers announce their stream port alone
// (create_reader).
void place_unicast_locators(fdds::DomainParticipantQos& qos, std::optional<uint32_t> block) {
  auto& metatraffic = qos.wire_protocol().builtin.metatrafficUnicastLocatorList;
  auto& defaults = qos.wire_protocol().default_unicast_locator_list;
  metatraffic.clear();
  defaults.clear();
  if (block) {
    metatraffic.push_back(shared_memory_locator(*block + kMetatrafficPort));
    defaults.push_back(shared_memory_locator(*block + kUserPort));
  }
  if (!has_udp_transport(qos)) return;
  metatraffic.push_back(udp_any_locator());
  defaults.push_back(udp_any_locator());
  announce_on_udp_multicast(qos);
}

// A tool's UDP receive buffer: what its samples wait in while the tool is not running. The recorder's 1 kHz streams
// are some 6000 datagrams a second on the MagFloor; a datagram on loopback holds about its length plus 1 kB of the
// socket's memory, so 4 MB rides out a tool held off its core for a few hundred ms (the kernel caps it at
// net.core.rmem_max, which ./magfloor setup raises to this).
constexpr int kToolReceiveBufferBytes = 4 * 1024 * 1024;

// The participant's own copy of the profile's UDP transport, with the tool's receive buffer.
void enlarge_udp_receive_buffer(fdds::DomainParticipantQos& qos) {
  for (auto& t : qos.transport().user_transports) {
    const auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t);
    if (!udp) continue;
    auto own = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(*udp);
    own->receiveBufferSize = kToolReceiveBufferBytes;
    t = own;
  }
}

// A tool's transports: the profile's without shared memory (a profile on Fast DDS's built-in transports gets UDPv4
// alone), every locator on UDP, and the tool's receive buffer.
void place_on_udp_only(fdds::DomainParticipantQos& qos) {
  auto& transport = qos.transport();
  if (transport.use_builtin_transports) {
    transport.use_builtin_transports = false;
    transport.user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  }
  auto& list = transport.user_transports;
  list.erase(std::remove_if(list.begin(), list.end(), [](const auto& t) {
               return std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(t) != nullptr;
             }), list.end());
  place_unicast_locators(qos, std::nullopt);
  enlarge_udp_receive_buffer(qos);
}

// The profile's kTypeInformationProperty: anything but "off" (or none) announces TypeInformation.
bool profile_announces_type_information(const fdds::DomainParticipantQos& qos) {
  const std::string* value =
      eprosima::fastrtps::rtps::PropertyPolicyHelper::find_property(qos.properties(), kTypeInformationProperty);
  if (!value || *value == "on") return true;
  if (*value == "off") return false;
  throw DdsError(std::string("participant profile property ") + kTypeInformationProperty + " is '" + *value +
                 "': give on or off");
}

// The properties of Fast DDS's builtin security plugins (DDS Security 1.1 §9.3.1, §9.4.1, §9.5.1), with this
// identity's files.
void add_security_properties(fdds::DomainParticipantQos& qos, const mf::security::SecurityFiles& f) {
  auto& properties = qos.properties().properties();
  const auto set = [&](const std::string& name, const std::string& value) {
    properties.erase(std::remove_if(properties.begin(), properties.end(),
                                    [&](const eprosima::fastrtps::rtps::Property& p) { return p.name() == name; }),
                     properties.end());
    properties.emplace_back(name, value);
  };
  const auto uri = [](const std::string& path) { return "file://" + path; };
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(f.identity_ca));
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(f.certificate));
  set("dds.sec.auth.builtin.PKI-DH.private_key", uri(f.private_key));
  if (!f.crl.empty()) set("dds.sec.auth.builtin.PKI-DH.identity_crl", uri(f.crl));
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(f.permissions_ca));
  set("dds.sec.access.builtin.Access-Permissions.governance", uri(f.governance));
  set("dds.sec.access.builtin.Access-Permissions.permissions", uri(f.permissions));
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

bool has_shared_memory_transport(const fdds::DomainParticipantQos& qos) {
  if (qos.transport().use_builtin_transports) return true;
  return std::any_of(qos.transport().user_transports.begin(), qos.transport().user_transports.end(), [](const auto& t) {
    return std::dynamic_pointer_cast<eprosima::fastdds::rtps::SharedMemTransportDescriptor>(t) != nullptr;
  });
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
  if (options.tool) place_on_udp_only(qos);
  if (options.security_dir.empty() &&
      eprosima::fastrtps::rtps::PropertyPolicyHelper::find_property(qos.properties(), "dds.sec.auth.plugin"))
    throw DdsError("participant profile '" + options.profile + "' turns DDS Security on, and no security directory " +
                   "was given (the installation's network.security, or --security-dir)");
  if (!options.security_dir.empty()) {
    const std::string identity = options.identity.empty() ? options.name : options.identity;
    const auto files = mf::security::files_in(std::filesystem::absolute(options.security_dir).string(), identity);
    try {
      grant_ = mf::security::verify_identity(files, identity, static_cast<int64_t>(std::time(nullptr)));
    } catch (const mf::security::SecurityError& e) {
      throw DdsError(std::string("security: identity ") + identity + " refused: " + e.what());
    }
    permissions_file_ = files.permissions;
    add_security_properties(qos, files);
  }
  announce_type_information_ = profile_announces_type_information(qos);
  shared_memory_ = has_shared_memory_transport(qos);
  static std::atomic<int> participants_in_process{0};
  port_block_ = mf::launch::shm_port_block(getpid(), participants_in_process++);
  if (shared_memory_) place_unicast_locators(qos, port_block_);
  // Writers announce TypeInformation; the type lookup service answers for the full types, so that a spy resolves
  // any writer's type, nested types included (DESIGN.md, Fast DDS notes). Every participant runs its client too:
  // Fast DDS 2.9 matches a server's request reader with every peer, and a peer without the client has no request
  // writer to answer its initial ACKNACK, which it then resends for good (16 messages a second to each peer,
  // measured with seven idle participants: 104 a second on each one's discovery port, 9 with the client).
  qos.wire_protocol().builtin.typelookup_config.use_server = true;
  qos.wire_protocol().builtin.typelookup_config.use_client = true;
  fdds::DomainParticipantListener* listener = options.listener;
  if (!listener && !options.tool) listener = (peer_log_ = std::make_unique<PeerLog>(name_)).get();
  const std::vector<pid_t> before = mf::realtime::own_thread_ids();
  participant_ = factory->create_participant(options.domain_id, qos, listener, fdds::StatusMask::none());
  const std::vector<pid_t> after = mf::realtime::own_thread_ids();
  std::set_difference(after.begin(), after.end(), before.begin(), before.end(), std::back_inserter(transport_threads_));
  if (!participant_)
    throw DdsError("could not create a DDS participant on domain " + std::to_string(options.domain_id) +
                   " with profile '" + options.profile + "'");
  participant_->register_content_filter_factory(kSectionFilterClass, &section_filter_factory());
  participant_->register_content_filter_factory(kSectionReportFilterClass, &section_report_filter_factory());
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw DdsError("could not create a publisher or subscriber");
}

Participant::~Participant() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  participant_->unregister_content_filter_factory(kSectionFilterClass);
  participant_->unregister_content_filter_factory(kSectionReportFilterClass);
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

std::string Participant::permission_refusal(std::string_view topic, bool publish) const {
  if (!grant_) return "";
  return mf::security::refusal(*grant_, std::string(topic), publish, permissions_file_);
}

fdds::Topic* Participant::make_topic(const std::string& name, fdds::TypeSupport& type) {
  // Announce the type by its TypeInformation only (unless the profile leaves that out too), not by a TypeObject in
  // discovery: Fast DDS 2.9 builds a DynamicType from a discovered TypeObject in its discovery thread, and crashes
  // there on an array of a struct it does not know (TypeObjectFactory::get_array_identifier). A spy asks the type
  // lookup service instead.
  type->auto_fill_type_object(false);
  type->auto_fill_type_information(announce_type_information_);
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK &&
      participant_->find_type(type.get_type_name()).empty())
    throw DdsError("could not register type " + type.get_type_name());
  fdds::Topic* topic = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!topic) throw DdsError("could not create topic " + name);
  topics_[name] = topic;
  return topic;
}

namespace {

// True if nothing on this host has the UDP port: a bind of our own, closed again before Fast DDS binds it (Fast DDS
// logs an error for a port it cannot bind; this way it is never asked to).
bool udp_port_free(uint32_t port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return false;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_ANY);
  const bool free = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  ::close(fd);
  return free;
}

// Across hosts the streams come over UDP: a port of the domain's range that Fast DDS's own numbering (7400 + 250 d
// + 10/11 + 2 p) reaches only past participant 95.
constexpr uint32_t kUdpStreamPortOffset = 205;
constexpr int kUdpStreamPortAttempts = 44;

// The attempt-th port of that range as a locator on every interface of the profile (0.0.0.0: Fast DDS expands it),
// with port 0 when the port is in use or out of range.
eprosima::fastrtps::rtps::Locator_t udp_port_candidate(uint32_t domain_id, int attempt) {
  const uint32_t port = 7400u + 250u * domain_id + kUdpStreamPortOffset + static_cast<uint32_t>(attempt);
  eprosima::fastrtps::rtps::Locator_t any;
  any.kind = LOCATOR_KIND_UDPv4;
  any.port = port <= 65535 && udp_port_free(port) ? port : 0;
  return any;
}

}  // namespace

fdds::DataReader* Participant::create_reader(fdds::TopicDescription* description, fdds::DataReaderQos qos,
                                             fdds::DataReaderListener* listener, const fdds::StatusMask& mask,
                                             bool stream) {
  if (!stream) return subscriber_->create_datareader(description, qos, listener, mask);
  std::lock_guard lock(stream_mutex_);
  if (!stream_locators_.empty() || stream_port_failed_) {
    qos.endpoint().unicast_locator_list = stream_locators_;
    return subscriber_->create_datareader(description, qos, listener, mask);
  }
  // The first stream reader opens the port. Fast DDS starts one receive thread for every port it opens (and says
  // nothing when a shared-memory port cannot be opened because another process has it): no new thread, try the next.
  fdds::DomainParticipantQos participant_qos;
  participant_->get_qos(participant_qos);
  const bool udp = !shared_memory_ && has_udp_transport(participant_qos);
  auto candidate = [&](int attempt) -> std::optional<eprosima::fastrtps::rtps::Locator_t> {
    if (shared_memory_) {
      if (attempt >= kStreamPortAttempts) return std::nullopt;
      return shared_memory_locator(port_block_ + kStreamPort +
                                   static_cast<uint32_t>(attempt) * 4u * mf::launch::kPortBlockStride);
    }
    if (!udp || attempt >= kUdpStreamPortAttempts) return std::nullopt;
    return udp_port_candidate(domain_id_, attempt);
  };
  for (int attempt = 0;; ++attempt) {
    const auto locator = candidate(attempt);
    if (!locator) break;
    if (locator->port == 0) continue;  // a UDP port in use or out of range
    eprosima::fastrtps::rtps::LocatorList_t locators;
    locators.push_back(*locator);
    qos.endpoint().unicast_locator_list = locators;
    const std::vector<pid_t> before = mf::realtime::own_thread_ids();
    fdds::DataReader* reader = subscriber_->create_datareader(description, qos, listener, mask);
    if (!reader) return nullptr;
    std::vector<pid_t> made;
    const std::vector<pid_t> after = mf::realtime::own_thread_ids();
    std::set_difference(after.begin(), after.end(), before.begin(), before.end(), std::back_inserter(made));
    if (!made.empty()) {
      stream_locators_ = locators;
      stream_threads_ = made;
      spdlog::debug("{}: stream port {} ({}), {} receive thread(s)", name_, locator->port,
                    shared_memory_ ? "shared memory" : "UDP", made.size());
      return reader;
    }
    subscriber_->delete_datareader(reader);
  }
  spdlog::warn("{}: no stream port could be opened; the 1 kHz topics arrive on the default locators", name_);
  stream_port_failed_ = true;
  qos.endpoint().unicast_locator_list.clear();
  return subscriber_->create_datareader(description, qos, listener, mask);
}

void Participant::watch_deadline(DeadlineWatched* reader) {
  std::lock_guard lock(watched_mutex_);
  watched_.push_back(reader);
}

void Participant::unwatch_deadline(DeadlineWatched* reader) {
  std::lock_guard lock(watched_mutex_);
  watched_.erase(std::remove(watched_.begin(), watched_.end(), reader), watched_.end());
}

void Participant::check_deadlines(int64_t now_ns) {
  std::lock_guard lock(watched_mutex_);
  for (DeadlineWatched* r : watched_) r->check_deadline(now_ns);
}

std::vector<pid_t> Participant::transport_threads() const { return transport_threads_; }

std::vector<pid_t> Participant::stream_threads() const {
  std::lock_guard lock(stream_mutex_);
  return stream_threads_;
}

fdds::ContentFilteredTopic* Participant::filtered_topic(fdds::Topic* related, const std::string& filter_name,
                                                        const std::string& expression,
                                                        const std::vector<std::string>& parameters,
                                                        const std::string& filter_class) {
  if (auto it = filtered_.find(filter_name); it != filtered_.end()) return it->second;
  const ReaderSideFilters readers_own;
  fdds::ContentFilteredTopic* cft =
      filter_class.empty()
          ? participant_->create_contentfilteredtopic(filter_name, related, expression, parameters)
          : participant_->create_contentfilteredtopic(filter_name, related, expression, parameters, filter_class.c_str());
  if (!cft) throw DdsError("could not create content filter '" + expression + "' on " + related->get_name());
  filtered_[filter_name] = cft;
  return cft;
}

}  // namespace mf::dds
