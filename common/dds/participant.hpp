#pragma once
// One DDS participant per process, made from the XML profiles in deploy/qos/, with the topics it uses.
#include <cstdint>
#include <map>
#include <mutex>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <sys/types.h>
#include <vector>

#include "common/dds/peer_log.hpp"
#include "common/security/identity_check.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

namespace mf::dds {

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ParticipantOptions {
  uint32_t domain_id = 0;
  std::string profile = "magfloor_localhost";  // participant profile in the QoS file
  std::string qos_file;                        // empty: default_qos_file()
  std::string name;                            // shown by the spy, e.g. "amplifier/3"
  std::string discovery_server;                // "ip:port": become a client of that discovery server
  // Told of discovery (participants, endpoints, types): the spy's. Not owned; must outlive the participant.
  eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr;
  // A tool that joins the domain and leaves it again (spy, recorder, ctl) shares no memory with the services: it
  // has no shared-memory transport, and all it sends and receives goes over UDP on loopback (the services announce
  // a UDP unicast locator beside their shared-memory ones for it, participant.cpp). A process killed while it
  // pushes into a shared-memory port holds that port's interprocess mutex for good: the port's listener and every
  // other writer to it lose 1 s on a timed-out lock each and then make the port anew, and a client that opened it
  // meanwhile wrote into a port no one listened on (measured: a `ctl status` right after a killed `ctl events
  // --follow` heard nothing for 3 s, 1 run in 6 of 20 kills; the controller logged "owner died without unlocking").
  // A first UDP send is a non-blocking sendto, where a first shared-memory send runs Fast DDS's 1 s healthy check
  // holding the participant's send mutex. Such a participant asks for a 4 MB receive buffer (participant.cpp), so
  // that its samples wait in the socket while it is held off its core.
  bool tool = false;
  // DDS Security (issue 20): the floor's security directory (tools/security/magfloor-certs makes it) and this
  // participant's identity in it (a service's instance name, a tool's role or role/instance). Empty: security off,
  // the profile as it is. Set: the identity is checked first (common/security/identity_check.hpp: a bad one is
  // refused with the file and the reason), then Fast DDS's PKI-DH, Permissions and AES-GCM-GMAC plugins run with it.
  std::string security_dir;
  std::string identity;
};

// A participant profile's property (deploy/qos/magfloor_qos.xml, <propertiesPolicy>) that leaves the types'
// TypeInformation out of every endpoint's discovery data when it is "off". Fast DDS 2.9 encodes that parameter in a
// form other vendors' DDS (Cyclone DDS 0.10) refuses, and they then drop the whole endpoint; without it they match
// by type name, and our spy falls back to its compiled-in types (deploy/README.md says what each choice costs).
inline constexpr const char* kTypeInformationProperty = "magfloor.type_information";

// A tool's DDS Security: on when $MAGFLOOR_SECURITY_DIR names the floor's security directory, with the identity
// $MAGFLOOR_IDENTITY, else `role` (magfloorctl, spy, recorder, magfloor-soak).
void use_tool_identity(ParticipantOptions& options, const std::string& role);

// $MAGFLOOR_QOS_FILE, else deploy/qos/magfloor_qos.xml of the source tree the binary was built from.
std::string default_qos_file();

// Loads a profiles file once per process. Throws DdsError naming the file if Fast DDS rejects it.
void load_qos_profiles(const std::string& file);

// A reader whose stream has a deadline, checked by whoever owns the participant (a service's command thread).
class DeadlineWatched {
 public:
  virtual ~DeadlineWatched() = default;
  virtual uint64_t check_deadline(int64_t now_ns) = 0;
};

class Participant {
 public:
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }
  const std::string& name() const { return name_; }
  uint32_t domain_id() const { return domain_id_; }

  // The topic of that name with type PubSubT, registering the type on first use.
  template <class PubSubT>
  eprosima::fastdds::dds::Topic* topic(std::string_view topic_name) {
    const std::string key(topic_name);
    if (auto it = topics_.find(key); it != topics_.end()) return it->second;
    eprosima::fastdds::dds::TypeSupport type(new PubSubT());
    return make_topic(key, type);
  }

  // A DataReader of this participant's subscriber. A `stream` reader (a 1 kHz topic, TopicSpec::stream) takes its
  // samples on the process's stream port: a shared-memory port of its own, announced alone, so that a writer on
  // this host sends each sample once, over shared memory (the profile's UDP transport would carry every sample a
  // second time), and Fast DDS's thread on that port is the one that feeds the loops (stream_threads()). Without
  // shared memory (across hosts, or a tool), the stream port is a UDP port of its own, for the same thread.
  eprosima::fastdds::dds::DataReader* create_reader(eprosima::fastdds::dds::TopicDescription* description,
                                                    eprosima::fastdds::dds::DataReaderQos qos,
                                                    eprosima::fastdds::dds::DataReaderListener* listener,
                                                    const eprosima::fastdds::dds::StatusMask& mask, bool stream);
  // The threads Fast DDS made to receive on the stream port (empty until the first stream reader, or when none
  // could be opened): the real-time policy's feed threads.
  std::vector<pid_t> stream_threads() const;
  // The threads Fast DDS made with the participant: its event thread (timers, announcements, heartbeats), the
  // receive threads of its discovery and default ports, the shared-memory watchdog: the real-time policy's
  // transport threads.
  std::vector<pid_t> transport_threads() const;
  bool has_shared_memory() const { return shared_memory_; }
  bool secure() const { return grant_.has_value(); }
  // Where its peer log reports refused peers besides the log (a service's events); null to stop. Not owned.
  void set_event_sink(EventSink* events) {
    if (peer_log_) peer_log_->set_events(events);
  }
  // Why the permissions let this participant not publish (or subscribe to) `topic`; "" when they do or security is
  // off. For the error of a writer or reader Fast DDS's access control refused.
  std::string permission_refusal(std::string_view topic, bool publish) const;
  // Whether its endpoints announce their types' TypeInformation in discovery (the profile's choice,
  // kTypeInformationProperty).
  bool announces_type_information() const { return announce_type_information_; }

  // The readers with a stream deadline (Reader registers itself); check_deadlines() counts their misses up to now
  // and reports new ones on mf/events (a service's command thread calls it, never a loop).
  void watch_deadline(DeadlineWatched* reader);
  void unwatch_deadline(DeadlineWatched* reader);
  void check_deadlines(int64_t now_ns);

  // A ContentFilteredTopic over `related`: DDS SQL (filter_class empty, e.g. "section_id = %0") or a registered
  // filter class (section_filter.hpp).
  eprosima::fastdds::dds::ContentFilteredTopic* filtered_topic(eprosima::fastdds::dds::Topic* related,
                                                               const std::string& filter_name,
                                                               const std::string& expression,
                                                               const std::vector<std::string>& parameters,
                                                               const std::string& filter_class = "");

 private:
  eprosima::fastdds::dds::Topic* make_topic(const std::string& name, eprosima::fastdds::dds::TypeSupport& type);

  std::string name_;
  uint32_t domain_id_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::map<std::string, eprosima::fastdds::dds::ContentFilteredTopic*> filtered_;
  bool shared_memory_ = false;
  bool announce_type_information_ = true;
  std::optional<mf::security::VerifiedGrant> grant_;  // security on: what the signed permissions grant it
  std::string permissions_file_;
  uint32_t port_block_ = 0;  // this participant's shared-memory ports (participant.cpp)
  std::unique_ptr<PeerLog> peer_log_;  // a service's, when no listener was given; outlives the participant
  mutable std::mutex stream_mutex_;
  eprosima::fastrtps::rtps::LocatorList_t stream_locators_;  // empty until opened
  bool stream_port_failed_ = false;                           // none could be opened: the default locators
  std::vector<pid_t> stream_threads_;
  std::vector<pid_t> transport_threads_;  // made while the participant was created
  std::mutex watched_mutex_;
  std::vector<DeadlineWatched*> watched_;
};

}  // namespace mf::dds
