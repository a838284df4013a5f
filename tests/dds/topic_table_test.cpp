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
#include "common/dds/topics.hpp"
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
    EXPECT_FALSE(t.writer().empty()) << t.name();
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
  }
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

}  // namespace
}  // namespace mf::testing
