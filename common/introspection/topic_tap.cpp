#include "common/introspection/topic_tap.hpp"

#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/DynamicType.h>

#include "common/dds/clock.hpp"
#include "common/introspection/dynamic_fields.hpp"
#include "common/introspection/id_text.hpp"
#include "common/introspection/raw_type.hpp"

namespace mf::introspection {
namespace fdds = eprosima::fastdds::dds;
namespace ft = eprosima::fastrtps::types;

namespace {

int64_t time_ns(const eprosima::fastrtps::rtps::Time_t& t) { return t.to_ns(); }

std::array<uint8_t, 16> bytes16(const eprosima::fastrtps::rtps::GUID_t& guid) {
  std::array<uint8_t, 16> out{};
  std::copy(guid.guidPrefix.value, guid.guidPrefix.value + 12, out.begin());
  std::copy(guid.entityId.value, guid.entityId.value + 4, out.begin() + 12);
  return out;
}

}  // namespace

fdds::DataReaderQos make_tap_qos(dds::Participant& participant, const std::string& topic,
                                 const std::vector<EndpointEntry>& writers, const TapOptions& options) {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  if (!options.reader_profile.empty()) {
    if (participant.subscriber()->get_datareader_qos_from_profile(options.reader_profile, qos) != ReturnCode_t::RETCODE_OK)
      throw dds::DdsError("reader profile '" + options.reader_profile + "' of " + topic + " is not in the QoS file");
  } else {
    bool all_reliable = !writers.empty(), all_durable = !writers.empty();
    for (const EndpointEntry& w : writers) {
      all_reliable = all_reliable && w.qos.reliable;
      all_durable = all_durable && w.qos.transient_local;
    }
    qos.reliability().kind = all_reliable ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
    qos.durability().kind = all_durable ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  }
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = options.history_depth;
  qos.resource_limits().max_samples_per_instance = options.history_depth;
  // Unlimited: a keyed topic keeps `depth` per instance, of every instance (Fast DDS's default stops at 10).
  qos.resource_limits().max_samples = -1;
  qos.resource_limits().max_instances = -1;
  qos.resource_limits().allocated_samples = std::min(options.history_depth, 100);
  qos.data_sharing().off();  // dynamic types are not bounded: no data sharing
  return qos;
}

TopicTap::TopicTap(dds::Participant& participant, const std::string& topic, const TypeEntry& type,
                   const fdds::DataReaderQos& qos, Consumer first)
    : participant_(participant), topic_(topic), type_(type), listener_(topic, nullptr) {
  if (first) add_consumer(std::move(first));
  // One raw type support per type name, registered under that name so that it matches the writers.
  fdds::DomainParticipant* p = participant.get();
  const std::string type_name = type.type->get_name();
  fdds::TypeSupport support = p->find_type(type_name);
  if (support.empty()) {
    support = fdds::TypeSupport(new RawPubSubType(type.type));
    if (support.register_type(p) != ReturnCode_t::RETCODE_OK)
      throw dds::DdsError("could not register the type " + type_name + " of " + topic);
  }
  // The type lookup service registers the types it resolves as DynamicPubSubTypes: those samples are taken decoded.
  raw_ = dynamic_cast<RawPubSubType*>(support.get());
  if (auto* dynamic = dynamic_cast<ft::DynamicPubSubType*>(support.get())) type_.type = dynamic->GetDynamicType();
  else if (!raw_) throw dds::DdsError("type " + type_name + " of " + topic + " is registered in the spy as another type");
  auto* t = dynamic_cast<fdds::Topic*>(p->lookup_topicdescription(topic));
  if (!t) t = p->create_topic(topic, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (!t) throw dds::DdsError("could not create the topic " + topic + " with type " + type_name);
  fdds::StatusMask mask = fdds::StatusMask::requested_deadline_missed();
  mask << fdds::StatusMask::liveliness_changed() << fdds::StatusMask::sample_lost()
       << fdds::StatusMask::subscription_matched() << fdds::StatusMask::requested_incompatible_qos();
  reader_ = participant.subscriber()->create_datareader(t, qos, &listener_, mask);
  if (!reader_) throw dds::DdsError("could not create a reader on " + topic + " (QoS not consistent?)");
  thread_ = std::thread([this] { run(); });
}

TopicTap::~TopicTap() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  participant_.subscriber()->delete_datareader(reader_);
}

int TopicTap::add_consumer(Consumer consumer) {
  std::lock_guard lock(consumers_mutex_);
  consumers_[next_consumer_] = std::move(consumer);
  return next_consumer_++;
}

void TopicTap::remove_consumer(int id) {
  std::lock_guard lock(consumers_mutex_);
  consumers_.erase(id);
}

void TopicTap::run() {
  fdds::WaitSet waitset;
  reader_->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
  waitset.attach_condition(reader_->get_statuscondition());
  ft::DynamicData_ptr data(ft::DynamicDataFactory::get_instance()->create_data(type_.type));
  RawSample raw;
  eprosima::fastrtps::rtps::SerializedPayload_t payload;
  diagnostics::Fields fields;
  fdds::SampleInfo info;
  // A fixed-size type is read where its values lie; any other through DynamicData (fixed_layout.hpp).
  const FixedLayout* fixed = raw_ ? raw_->fixed_layout() : nullptr;
  while (!stop_) {
    fdds::ConditionSeq active;
    waitset.wait(active, eprosima::fastrtps::Duration_t(0, 100'000'000));
    void* sample = raw_ ? static_cast<void*>(&raw) : static_cast<void*>(data.get());
    while (!stop_ && reader_->take_next_sample(sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const auto& id = info.sample_identity;
      std::array<uint8_t, 16> instance{};
      for (size_t i = 0; i < 16; ++i) instance[i] = info.instance_handle.value[i];
      const int64_t now = dds::wall_ns();
      stats_.on_sample(now, time_ns(info.source_timestamp), bytes16(id.writer_guid()), id.sequence_number().to64long(),
                       instance);
      std::lock_guard lock(consumers_mutex_);
      if (consumers_.empty()) continue;
      if (!fixed || !fixed->decode(raw.bytes, fields)) {
        fields.clear();
        if (raw_ && !raw_->decode(raw, *data, payload)) {
          ++undecodable_;
          continue;
        }
        flatten(*data, type_.type, fields);
      }
      const diagnostics::SampleMeta meta{time_ns(info.source_timestamp), time_ns(info.reception_timestamp),
                                         id_text(id.writer_guid()), id.sequence_number().to64long()};
      for (auto& [cid, consumer] : consumers_) consumer(meta, fields);
    }
  }
  waitset.detach_condition(reader_->get_statuscondition());
}

}  // namespace mf::introspection
