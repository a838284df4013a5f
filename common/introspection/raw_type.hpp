#pragma once
// A type support that keeps each sample's serialized bytes as they came: the spy counts and times samples without
// decoding them, and decodes (by the DynamicType) only the ones someone prints or records.
#include <cstdint>
#include <optional>
#include <vector>

#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastrtps/types/DynamicPubSubType.h>
#include <fastrtps/types/DynamicTypePtr.h>

#include "common/introspection/fixed_layout.hpp"

namespace mf::introspection {

struct RawSample {
  std::vector<uint8_t> bytes;  // the CDR payload, encapsulation header included
};

class RawPubSubType : public eprosima::fastdds::dds::TopicDataType {
 public:
  // Registered under the type's own name, keyed as it is, so that it matches the writers of that type.
  explicit RawPubSubType(const eprosima::fastrtps::types::DynamicType_ptr& type);

  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override;
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override;
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override;
  void* createData() override;
  void deleteData(void* data) override;
  bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5 = false) override;

  // Decodes a raw sample into `out` (made from this type) through the caller's `scratch`. False if the bytes do
  // not decode.
  bool decode(const RawSample& raw, eprosima::fastrtps::types::DynamicData& out,
              eprosima::fastrtps::rtps::SerializedPayload_t& scratch);
  // The type's plain-CDR reading plan (fixed_layout.hpp), or nullptr if its samples can differ in size or shape.
  const FixedLayout* fixed_layout() const { return fixed_ ? &*fixed_ : nullptr; }

 private:
  eprosima::fastrtps::types::DynamicPubSubType dynamic_;
  std::optional<FixedLayout> fixed_;  // its key hash and its values straight from the bytes, where the type allows
};

// True if any member of the struct (or of the structs it derives from) is a @key.
bool is_keyed(const eprosima::fastrtps::types::DynamicType_ptr& type);

}  // namespace mf::introspection
