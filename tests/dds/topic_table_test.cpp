// deploy/topics.textproto, common/dds/topics.hpp and deploy/qos/magfloor_qos.xml describe the same topics.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include <google/protobuf/text_format.h>

#include "common/config/topic_table.pb.h"
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include "common/dds/participant.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/topics.hpp"
#include "common/dds/writer.hpp"
#include "common/introspection/qos_table.hpp"
#include "coilsPubSubTypes.h"
#include "systemPubSubTypes.h"
#include "tests/support/process.hpp"

namespace mf::testing {
namespace {

mf::config::TopicTable load_table() {
  std::ifstream in(std::string(MAGFLOOR_SOURCE_ROOT) + "/deploy/topics.textproto");
  std::stringstream text;
  text << in.rdbuf();
  mf::config::TopicTable table;
  EXPECT_TRUE(google::protobuf::TextFormat::ParseFromString(text.str(), &table));
  return table;
}

TEST(TopicTable, ListsExactlyTheTopicsTheCodeUses) {
  const auto table = load_table();
  std::set<std::string> listed;
  for (const auto& t : table.topic()) {
    EXPECT_TRUE(listed.insert(t.name()).second) << t.name() << " listed twice";
    EXPECT_GT(t.writers_size(), 0) << t.name();
    EXPECT_GT(t.readers_size(), 0) << t.name();
    EXPECT_FALSE(t.rate().empty()) << t.name();
  }
  std::set<std::string> used;
  for (const auto& spec : mf::dds::kAllTopics) {
    used.insert(std::string(spec.name));
    const auto it = std::find_if(table.topic().begin(), table.topic().end(),
                                 [&](const auto& t) { return t.name() == spec.name; });
    ASSERT_NE(it, table.topic().end()) << spec.name << " is not in deploy/topics.textproto";
    EXPECT_EQ(it->writer_profile(), spec.writer_profile);
    EXPECT_EQ(it->reader_profile(), spec.reader_profile);
    EXPECT_EQ(it->stream(), spec.stream) << spec.name;
    EXPECT_DOUBLE_EQ(it->deadline_s(), spec.deadline_s) << spec.name;
  }
  EXPECT_EQ(listed, used);
}

// The largest floor the profiles are built for, by key (deploy/qos/magfloor_qos.xml's header): Fast DDS 2.9's
// default of 10 instances dropped a MagFloor's services past the tenth from every reader of their state.
int instances_needed(const std::string& key) {
  if (key == "mover_id" || key == "rig_id") return 256;
  if (key == "section_id" || key == "instance") return 1024;
  if (key == "instance, loop") return 4096;
  ADD_FAILURE() << "no instance bound for the key '" << key << "'";
  return 0;
}

TEST(TopicTable, EveryProfileIsInTheQosFile) {
  mf::dds::ParticipantOptions o;
  o.domain_id = test_domain_id();
  mf::dds::Participant p(o);
  const auto table = load_table();
  for (const auto& t : table.topic()) {
    eprosima::fastdds::dds::DataWriterQos wq;
    eprosima::fastdds::dds::DataReaderQos rq;
    EXPECT_EQ(p.publisher()->get_datawriter_qos_from_profile(t.writer_profile(), wq), ReturnCode_t::RETCODE_OK)
        << t.writer_profile();
    EXPECT_EQ(p.subscriber()->get_datareader_qos_from_profile(t.reader_profile(), rq), ReturnCode_t::RETCODE_OK)
        << t.reader_profile();
    // A reader may not ask for a tighter deadline than its writer offers, or it would never match.
    EXPECT_GE(rq.deadline().period.to_ns(), wq.deadline().period.to_ns()) << t.name();
    EXPECT_EQ(wq.publish_mode().kind, eprosima::fastdds::dds::SYNCHRONOUS_PUBLISH_MODE) << t.name();
    if (t.stream()) {
      // A stream: best effort, the newest sample only, and no DDS deadline (its timer would wake Fast DDS's event
      // thread for every sample; the consumer counts the table's deadline instead).
      EXPECT_EQ(wq.reliability().kind, eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS) << t.name();
      EXPECT_EQ(rq.history().depth, 1) << t.name();
      EXPECT_EQ(wq.deadline().period, eprosima::fastrtps::c_TimeInfinite) << t.name();
      EXPECT_EQ(rq.deadline().period, eprosima::fastrtps::c_TimeInfinite) << t.name();
    }
    if (!t.key().empty()) {
      EXPECT_GE(wq.resource_limits().max_instances, instances_needed(t.key())) << t.writer_profile();
      EXPECT_GE(rq.resource_limits().max_instances, instances_needed(t.key())) << t.reader_profile();
      EXPECT_GE(rq.resource_limits().max_samples_per_instance, rq.history().depth) << t.reader_profile();
    }
  }
}

// Over DDS between two participants: a reader of each kind (reliable, and a best-effort stream) gets every one of
// more instances than Fast DDS's default keeps.
template <class PubSubT, class SetKey, class KeyOf>
std::set<std::string> instances_received(const mf::dds::TopicSpec& spec, int instances, SetKey set_key, KeyOf key_of) {
  mf::dds::ParticipantOptions wo, ro;
  wo.domain_id = ro.domain_id = test_domain_id();
  wo.name = "test/instances-writer";
  ro.name = "test/instances-reader";
  mf::dds::Participant writer_participant(wo), reader_participant(ro);
  mf::dds::Writer<PubSubT> writer(writer_participant, spec);
  mf::dds::Reader<PubSubT> reader(reader_participant, spec);
  std::set<std::string> received;
  typename PubSubT::type sample;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (static_cast<int>(received.size()) < instances && std::chrono::steady_clock::now() < until) {
    if (writer.matched() > 0)  // a best-effort sample sent before the match is gone: each round sends all again
      for (int i = 0; i < instances; ++i) {
        set_key(sample, i);
        writer.write(sample);
      }
    if (reader.wait_for_data(std::chrono::milliseconds(50)))
      while (reader.take(sample)) received.insert(key_of(sample));
  }
  return received;
}

TEST(TopicTable, ReadersGetMoreInstancesThanFastDdsKeepsByDefault) {
  constexpr int kInstances = 40;
  const auto loops = instances_received<mf::msg::LoopReportPubSubType>(
      mf::dds::kLoopReportTopic, kInstances,
      [](mf::msg::LoopReport& r, int i) {
        r.instance("amplifier/" + std::to_string(i / 2));
        r.loop(i % 2 ? "fieldbus" : "feed");
      },
      [](const mf::msg::LoopReport& r) { return r.instance().to_string() + " " + r.loop().to_string(); });
  EXPECT_EQ(loops.size(), static_cast<size_t>(kInstances));
  const auto sections = instances_received<mf::msg::CoilFeedbackPubSubType>(
      mf::dds::kCoilFeedbackTopic, kInstances, [](mf::msg::CoilFeedback& f, int i) { f.section_id(static_cast<uint16_t>(i)); },
      [](const mf::msg::CoilFeedback& f) { return std::to_string(f.section_id()); });
  EXPECT_EQ(sections.size(), static_cast<size_t>(kInstances));
}

TEST(TopicTable, DefaultParticipantProfileStaysOnThisHost) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  mf::dds::load_qos_profiles(mf::dds::default_qos_file());
  ASSERT_EQ(eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
                "magfloor_localhost", qos),
            ReturnCode_t::RETCODE_OK);
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  bool udp_loopback_only = false;
  for (const auto& t : qos.transport().user_transports) {
    if (auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t)) {
      ASSERT_EQ(udp->interfaceWhiteList.size(), 1u);
      EXPECT_EQ(udp->interfaceWhiteList[0], "127.0.0.1");
      udp_loopback_only = true;
    }
  }
  EXPECT_TRUE(udp_loopback_only);
}

TEST(TopicTable, TheForeignQosTableInDocsIsTheGeneratedOne) {
  mf::dds::load_qos_profiles(mf::dds::default_qos_file());
  const std::string generated = mf::introspection::qos_table_markdown(mf::introspection::qos_table(load_table()));
  std::ifstream in(std::string(MAGFLOOR_SOURCE_ROOT) + "/docs/interop/QOS.md");
  std::stringstream committed;
  committed << in.rdbuf();
  EXPECT_EQ(committed.str(), generated)
      << "docs/interop/QOS.md is not current: build/bin/magfloor-qos-table --out docs/interop/QOS.md";
  // It says what the profiles say, e.g. the amplifiers' readers of coil targets: best effort, no DDS deadline.
  EXPECT_NE(generated.find("| `mf/coil_targets` | `mf::msg::CoilTargets` | best effort | volatile | none | automatic |"
                           " shared | default | keep last 1 |"),
            std::string::npos) << generated;
}

// Another vendor's DDS joins a floor on magfloor_interop: this host only, as the default, and no TypeInformation.
TEST(TopicTable, TheInteropProfileStaysOnThisHostAndLeavesTypeInformationOut) {
  mf::dds::load_qos_profiles(mf::dds::default_qos_file());
  eprosima::fastdds::dds::DomainParticipantQos qos;
  ASSERT_EQ(eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
                "magfloor_interop", qos),
            ReturnCode_t::RETCODE_OK);
  EXPECT_FALSE(qos.transport().use_builtin_transports);
  for (const auto& t : qos.transport().user_transports)
    if (auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t))
      EXPECT_EQ(udp->interfaceWhiteList, std::vector<std::string>{"127.0.0.1"});
  mf::dds::ParticipantOptions o;
  o.domain_id = test_domain_id();
  o.profile = "magfloor_interop";
  EXPECT_FALSE(mf::dds::Participant(o).announces_type_information());
  o.profile = "magfloor_localhost";
  EXPECT_TRUE(mf::dds::Participant(o).announces_type_information());
}

TEST(TopicTable, AProfilesTypeInformationPropertyIsOnOrOff) {
  const std::string file = "/tmp/mf_type_information_" + std::to_string(test_domain_id()) + ".xml";
  std::ofstream(file) << R"(<?xml version="1.0" encoding="UTF-8"?>
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <participant profile_name="maybe_types">
    <rtps><propertiesPolicy><properties><property><name>magfloor.type_information</name><value>maybe</value>
    </property></properties></propertiesPolicy></rtps>
  </participant>
</profiles>)";
  mf::dds::ParticipantOptions o;
  o.domain_id = test_domain_id();
  o.qos_file = file;
  o.profile = "maybe_types";
  try {
    mf::dds::Participant p(o);
    ADD_FAILURE() << "a participant was made with magfloor.type_information 'maybe'";
  } catch (const mf::dds::DdsError& e) {
    EXPECT_STREQ(e.what(), "participant profile property magfloor.type_information is 'maybe': give on or off");
  }
  std::remove(file.c_str());
}

}  // namespace
}  // namespace mf::testing
