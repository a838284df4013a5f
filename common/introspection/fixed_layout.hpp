#pragma once
// A reading plan for a type whose samples are all one plain-CDR size: every scalar's offset in the payload and its
// path, computed once from the DynamicType, so that a 1 kHz topic is flattened by reading each value where it lies
// instead of through DynamicData (which builds its members and their paths again for every sample: the recorder
// kept 35-65 % of eight 1 kHz topics that way, its tap threads at a core and a half). The project's 1 kHz types are
// @final and fixed-size (DESIGN.md), so they all have one; any type with a string, a sequence, an enum, a union, a
// base type or mutable members has none, and goes the DynamicData way. Same paths and values as flatten().
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <fastrtps/types/DynamicTypePtr.h>

#include "common/diagnostics/fields.hpp"

namespace mf::introspection {

class FixedLayout {
 public:
  // The plan for `type`, or nullopt if its samples can differ in size or shape.
  static std::optional<FixedLayout> of(const eprosima::fastrtps::types::DynamicType_ptr& type);

  // Flattens one serialized sample (its encapsulation header first) into `out`: the paths when `out` does not hold
  // this layout's fields yet, only the values after. False, and `out` untouched, if the bytes are not plain CDR
  // (XCDR1, either byte order) of this size.
  bool decode(const std::vector<uint8_t>& bytes, diagnostics::Fields& out) const;

  // The instance's key hash as the writer's generated type support computes it (RTPS 9.6.3.8): the @key members
  // serialized big-endian CDR into 16 zero-padded bytes. False where that is not this (no key, a key of more than
  // 16 bytes, which is hashed by MD5 instead, or a key inside a nested struct), or the bytes are not this type.
  // Fast DDS asks a reader's type for it on every sample it receives on a keyed topic: through DynamicData that
  // cost the recorder's one shared-memory receive thread a DynamicData built (and exceptions thrown) per sample.
  bool key_hash(const std::vector<uint8_t>& bytes, uint8_t (&hash)[16]) const;

  size_t columns() const { return columns_.size(); }
  uint32_t payload_bytes() const { return size_; }  // after the 4-byte encapsulation header

  enum class Kind : uint8_t { kBool, kByte, kChar, kInt16, kInt32, kInt64, kUint16, kUint32, kUint64, kFloat32, kFloat64 };
  struct Column {
    std::string path;
    Kind kind;
    uint32_t offset;  // from the end of the encapsulation header, aligned as XCDR1 aligns it
  };

 private:
  // Plain CDR of this size; `little`: its byte order.
  bool valid_payload(const std::vector<uint8_t>& bytes, bool& little) const;

  std::vector<Column> columns_;
  std::vector<size_t> key_columns_;  // indexes into columns_, in declaration order
  bool key_supported_ = true;
  uint32_t size_ = 0;
  friend struct FixedLayoutBuilder;
};

}  // namespace mf::introspection
