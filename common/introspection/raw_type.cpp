#include "common/introspection/raw_type.hpp"

#include <cstring>
#include <map>

#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/DynamicTypeMember.h>
#include <fastrtps/types/MemberDescriptor.h>

namespace mf::introspection {
namespace ft = eprosima::fastrtps::types;
namespace rtps = eprosima::fastrtps::rtps;

bool is_keyed(const ft::DynamicType_ptr& type) {
  std::map<ft::MemberId, ft::DynamicTypeMember*> members;
  type->get_all_members(members);
  for (const auto& [id, m] : members)
    if (m->get_descriptor()->annotation_is_key()) return true;
  return false;
}

RawPubSubType::RawPubSubType(const ft::DynamicType_ptr& type) : dynamic_(type), fixed_(FixedLayout::of(type)) {
  setName(type->get_name().c_str());
  m_typeSize = 4096;  // the reader's payloads start at this and grow as needed
  m_isGetKeyDefined = is_keyed(type);
  auto_fill_type_object(false);
  auto_fill_type_information(false);
}

bool RawPubSubType::serialize(void*, rtps::SerializedPayload_t*) { return false; }  // read only

bool RawPubSubType::deserialize(rtps::SerializedPayload_t* payload, void* data) {
  auto* raw = static_cast<RawSample*>(data);
  raw->bytes.assign(payload->data, payload->data + payload->length);  // keeps its capacity: no allocation once grown
  return true;
}

std::function<uint32_t()> RawPubSubType::getSerializedSizeProvider(void* data) {
  auto* raw = static_cast<RawSample*>(data);
  return [raw] { return static_cast<uint32_t>(raw->bytes.size()); };
}

void* RawPubSubType::createData() { return new RawSample(); }
void RawPubSubType::deleteData(void* data) { delete static_cast<RawSample*>(data); }

bool RawPubSubType::decode(const RawSample& raw, ft::DynamicData& out, rtps::SerializedPayload_t& scratch) {
  if (scratch.max_size < raw.bytes.size()) scratch.reserve(static_cast<uint32_t>(raw.bytes.size()));
  std::memcpy(scratch.data, raw.bytes.data(), raw.bytes.size());
  scratch.length = static_cast<uint32_t>(raw.bytes.size());
  scratch.pos = 0;
  return dynamic_.deserialize(&scratch, &out);
}

bool RawPubSubType::getKey(void* data, rtps::InstanceHandle_t* handle, bool force_md5) {
  // Fast DDS asks for it on every sample of a keyed topic it receives: read from the bytes where the type allows.
  uint8_t hash[16];
  if (!force_md5 && fixed_ && fixed_->key_hash(static_cast<RawSample*>(data)->bytes, hash)) {
    std::memcpy(static_cast<rtps::octet*>(handle->value), hash, sizeof hash);
    return true;
  }
  ft::DynamicData_ptr decoded(ft::DynamicDataFactory::get_instance()->create_data(dynamic_.GetDynamicType()));
  rtps::SerializedPayload_t scratch;
  return decode(*static_cast<RawSample*>(data), *decoded, scratch) && dynamic_.getKey(decoded.get(), handle, force_md5);
}

}  // namespace mf::introspection
