// The recorder's fast path (common/introspection/fixed_layout.hpp) against the DynamicData path it stands in for:
// every contract type's sample, serialized by its generated type support, flattened both ways.
#include "common/introspection/fixed_layout.hpp"

#include <gtest/gtest.h>

#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/TypeObjectFactory.h>

#include "common/dds/type_objects.hpp"
#include "common/diagnostics/fields.hpp"
#include "common/introspection/dynamic_fields.hpp"
#include "common/introspection/raw_type.hpp"
#include "tests/dds/contract_types.hpp"
#include "tests/dds/samples.hpp"

namespace mf::testing {
namespace {

namespace ft = eprosima::fastrtps::types;
using mf::introspection::FixedLayout;

ft::DynamicType_ptr compiled_type(const std::string& name) {
  mf::dds::register_type_objects();
  auto* factory = ft::TypeObjectFactory::get_instance();
  const ft::TypeIdentifier* id = factory->get_type_identifier(name, true);
  const ft::TypeObject* object = id ? factory->get_type_object(name, true) : nullptr;
  return object ? factory->build_dynamic_type(name, id, object) : ft::DynamicType_ptr();
}

template <class PubSub>
std::vector<uint8_t> serialized(int k) {
  typename PubSub::type sample;
  fill(sample, k);
  PubSub support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(support.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(support.serialize(&sample, &payload));
  return {payload.data, payload.data + payload.length};
}

diagnostics::Fields by_dynamic_data(const ft::DynamicType_ptr& type, const std::vector<uint8_t>& bytes) {
  introspection::RawPubSubType raw(type);
  ft::DynamicData_ptr data(ft::DynamicDataFactory::get_instance()->create_data(type));
  eprosima::fastrtps::rtps::SerializedPayload_t scratch;
  EXPECT_TRUE(raw.decode({bytes}, *data, scratch));
  diagnostics::Fields fields;
  introspection::flatten(*data, type, fields);
  return fields;
}

void expect_same(const diagnostics::Fields& want, const diagnostics::Fields& got, const std::string& type) {
  ASSERT_EQ(want.size(), got.size()) << type;
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(want[i].path, got[i].path) << type;
    EXPECT_EQ(want[i].value.index(), got[i].value.index()) << type << " " << want[i].path;
    // The same text, but for the sign of a zero: the wire carries -0.0f, which DynamicData hands back as 0.
    if (diagnostics::value_text(want[i].value) != diagnostics::value_text(got[i].value)) {
      EXPECT_EQ(diagnostics::value_number(want[i].value), 0.0) << type << " " << want[i].path;
      EXPECT_EQ(diagnostics::value_number(got[i].value), 0.0) << type << " " << want[i].path;
    }
  }
}

TEST(FixedLayout, ReadsEveryFixedSizeContractTypeAsDynamicDataDoesAndRefusesTheRest) {
  int fixed = 0, dynamic = 0;
  std::vector<std::string> fixed_streams_missing;
  for_each_topic([&]<class PubSub>(const mf::dds::TopicSpec& spec) {
    PubSub support;
    const std::string name = support.getName();
    const auto type = compiled_type(name);
    ASSERT_TRUE(type) << name;
    const auto layout = FixedLayout::of(type);
    if (spec.stream && !layout) fixed_streams_missing.push_back(std::string(spec.name));
    if (!layout) {
      ++dynamic;
      return;
    }
    ++fixed;
    for (int k : {1, 7}) {  // the second sample reuses the first one's paths and replaces every value
      static diagnostics::Fields reused;
      if (k == 1) reused.clear();
      const auto bytes = serialized<PubSub>(k);
      ASSERT_TRUE(layout->decode(bytes, reused)) << name << ": " << bytes.size() << " bytes, layout "
                                                  << layout->payload_bytes();
      expect_same(by_dynamic_data(type, bytes), reused, name);
    }
    // Bytes of another size are not this type: refused, the fields untouched.
    auto bytes = serialized<PubSub>(3);
    bytes.resize(bytes.size() > 8 ? bytes.size() - 8 : 0);
    diagnostics::Fields untouched{{"x", uint64_t{1}}};
    EXPECT_FALSE(layout->decode(bytes, untouched)) << name;
    EXPECT_EQ(untouched.size(), 1u);
  });
  // The 1 kHz streams are @final and fixed-size (DESIGN.md), so each has its fast path; the rest (strings,
  // sequences) go through DynamicData.
  EXPECT_TRUE(fixed_streams_missing.empty()) << fixed_streams_missing.front();
  EXPECT_GE(fixed, 6);
  EXPECT_GE(dynamic, 1);
}

// The key hash Fast DDS asks the recorder's type for on every sample must be the writer's own, or the samples of
// two sections would be one instance (and keep-last would drop one of them).
TEST(FixedLayout, KeyHashIsTheGeneratedTypeSupportsOwn) {
  int keyed = 0;
  for_each_topic([&]<class PubSub>(const mf::dds::TopicSpec&) {
    PubSub support;
    if (!support.m_isGetKeyDefined) return;
    const auto type = compiled_type(support.getName());
    const auto layout = FixedLayout::of(type);
    if (!layout) return;
    for (int k : {1, 4}) {
      typename PubSub::type sample;
      fill(sample, k);
      eprosima::fastrtps::rtps::InstanceHandle_t want;
      ASSERT_TRUE(support.getKey(&sample, &want, false));
      const auto bytes = serialized<PubSub>(k);
      uint8_t got[16];
      ASSERT_TRUE(layout->key_hash(bytes, got)) << support.getName();
      introspection::RawPubSubType raw(type);
      introspection::RawSample raw_sample{bytes};
      eprosima::fastrtps::rtps::InstanceHandle_t through_raw;
      ASSERT_TRUE(raw.getKey(&raw_sample, &through_raw, false));
      for (int i = 0; i < 16; ++i) {
        EXPECT_EQ(got[i], static_cast<const eprosima::fastrtps::rtps::octet*>(want.value)[i]) << support.getName() << " byte " << i;
        EXPECT_EQ(static_cast<const eprosima::fastrtps::rtps::octet*>(through_raw.value)[i],
                  static_cast<const eprosima::fastrtps::rtps::octet*>(want.value)[i]);
      }
    }
    ++keyed;
  });
  EXPECT_GE(keyed, 4);  // pose, coil targets and feedback, controller status at least
}

TEST(FixedLayout, AStringOrASequenceHasNoFixedLayout) {
  EXPECT_FALSE(FixedLayout::of(compiled_type("mf::msg::Command")));
  EXPECT_FALSE(FixedLayout::of(compiled_type("mf::msg::Event")));
}

}  // namespace
}  // namespace mf::testing
