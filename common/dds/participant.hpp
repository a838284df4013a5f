#pragma once
// One DDS participant per process, made from the XML profiles in deploy/qos/, with the topics it uses.
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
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
};

// $MAGFLOOR_QOS_FILE, else deploy/qos/magfloor_qos.xml of the source tree the binary was built from.
std::string default_qos_file();

// Loads a profiles file once per process. Throws DdsError naming the file if Fast DDS rejects it.
void load_qos_profiles(const std::string& file);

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
};

}  // namespace mf::dds
