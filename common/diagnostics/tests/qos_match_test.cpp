#include "common/diagnostics/qos_match.hpp"

#include <gtest/gtest.h>


namespace mf::diagnostics {
namespace {

// The floor's command reader (deploy/qos/magfloor_qos.xml, mf.command.reader): reliable, volatile.
EndpointQos command_reader() {
  EndpointQos q;
  q.reliable = true;
  return q;
}

TEST(QosMatch, TheFloorsOwnWriterMatchesItsReader) {
  EXPECT_TRUE(qos_mismatches(command_reader(), command_reader()).empty());
}

TEST(QosMatch, AStrongerOfferMatchesAWeakerRequest) {
  EndpointQos reader;  // best effort, volatile, no deadline, automatic liveliness, infinite lease
  EndpointQos writer;
  writer.reliable = true;
  writer.transient_local = true;
  writer.deadline_s = 0.005;
  writer.liveliness = LivelinessKind::kManualByTopic;
  writer.liveliness_lease_s = 0.25;
  EXPECT_TRUE(qos_mismatches(writer, reader).empty());
}

TEST(QosMatch, ABestEffortWriterDoesNotReachAReliableReader) {
  const auto why = qos_mismatches(EndpointQos{}, command_reader());
  ASSERT_EQ(why.size(), 1u);
  EXPECT_EQ(why[0], "reliability: the reader asks for reliable, the writer offers best effort");
}

TEST(QosMatch, OwnershipMustBeTheSameKindBothWays) {
  EndpointQos exclusive;
  exclusive.exclusive_ownership = true;
  ASSERT_EQ(qos_mismatches(exclusive, EndpointQos{}).size(), 1u);
  EXPECT_EQ(qos_mismatches(exclusive, EndpointQos{})[0], "ownership: the reader's is shared, the writer's exclusive");
  EXPECT_EQ(qos_mismatches(EndpointQos{}, exclusive).size(), 1u);
  EXPECT_TRUE(qos_mismatches(exclusive, exclusive).empty());
}

TEST(QosMatch, AWriterMustOfferADeadlineAtLeastAsShortAsRequested) {
  EndpointQos reader;
  reader.deadline_s = 0.005;
  EndpointQos writer;  // infinite
  ASSERT_EQ(qos_mismatches(writer, reader).size(), 1u);
  EXPECT_EQ(qos_mismatches(writer, reader)[0], "deadline: the reader asks for 5 ms, the writer offers infinite");
  writer.deadline_s = 0.025;
  EXPECT_EQ(qos_mismatches(writer, reader)[0], "deadline: the reader asks for 5 ms, the writer offers 25 ms");
  writer.deadline_s = 0.005;
  EXPECT_TRUE(qos_mismatches(writer, reader).empty());
}

TEST(QosMatch, DurabilityLivelinessAndPartitionsEachGiveTheirReason) {
  EndpointQos reader;
  reader.transient_local = true;
  reader.liveliness = LivelinessKind::kManualByParticipant;
  reader.liveliness_lease_s = 2;
  reader.partitions = {"floor"};
  const auto why = qos_mismatches(EndpointQos{}, reader);
  ASSERT_EQ(why.size(), 4u);
  EXPECT_EQ(why[0], "durability: the reader asks for transient local, the writer offers volatile");
  EXPECT_EQ(why[1], "liveliness: the reader asks for manual by participant, the writer offers automatic");
  EXPECT_EQ(why[2], "liveliness lease: the reader asks for 2000 ms, the writer offers infinite");
  EXPECT_EQ(why[3], "partition: the reader is in partitions floor, the writer in the default partition");
}

TEST(QosMatch, PartitionsMatchOnAnyCommonName) {
  EndpointQos a, b;
  a.partitions = {"floor", "lab"};
  b.partitions = {"lab"};
  EXPECT_TRUE(qos_mismatches(a, b).empty());
  b.partitions = {""};  // the default partition named explicitly
  EXPECT_FALSE(qos_mismatches(a, b).empty());
  EXPECT_TRUE(qos_mismatches(EndpointQos{}, b).empty());
}

}  // namespace
}  // namespace mf::diagnostics
