#pragma once
// A Fast DDS endpoint's QoS (a discovered writer's or reader's, or a profile's of deploy/qos/magfloor_qos.xml) as
// the policies matching depends on (common/diagnostics/qos_match.hpp).
#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastrtps/types/TypesBase.h>

#include "common/diagnostics/qos_match.hpp"
#include "common/introspection/domain_graph.hpp"

namespace mf::introspection {

inline diagnostics::LivelinessKind liveliness_kind(eprosima::fastdds::dds::LivelinessQosPolicyKind kind) {
  namespace fdds = eprosima::fastdds::dds;
  switch (kind) {
    case fdds::AUTOMATIC_LIVELINESS_QOS: return diagnostics::LivelinessKind::kAutomatic;
    case fdds::MANUAL_BY_PARTICIPANT_LIVELINESS_QOS: return diagnostics::LivelinessKind::kManualByParticipant;
    case fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS: return diagnostics::LivelinessKind::kManualByTopic;
  }
  return diagnostics::LivelinessKind::kAutomatic;
}

// Qos: Fast DDS's WriterQos or ReaderQos (a proxy's m_qos, a profile's attributes' qos).
template <class Qos>
diagnostics::EndpointQos endpoint_qos(const Qos& qos) {
  namespace fdds = eprosima::fastdds::dds;
  diagnostics::EndpointQos q;
  q.reliable = qos.m_reliability.kind == fdds::RELIABLE_RELIABILITY_QOS;
  q.transient_local = qos.m_durability.kind != fdds::VOLATILE_DURABILITY_QOS;
  q.deadline_s = period_s(qos.m_deadline.period);
  q.exclusive_ownership = qos.m_ownership.kind == fdds::EXCLUSIVE_OWNERSHIP_QOS;
  q.liveliness = liveliness_kind(qos.m_liveliness.kind);
  q.liveliness_lease_s = period_s(qos.m_liveliness.lease_duration);
  q.partitions = qos.m_partition.names();
  return q;
}

}  // namespace mf::introspection
