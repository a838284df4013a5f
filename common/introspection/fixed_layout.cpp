#include "common/introspection/fixed_layout.hpp"

#include <cstring>
#include <map>

#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/DynamicTypeMember.h>
#include <fastrtps/types/MemberDescriptor.h>
#include <fastrtps/types/TypeDescriptor.h>

namespace mf::introspection {
namespace ft = eprosima::fastrtps::types;
using Kind = FixedLayout::Kind;

namespace {

std::optional<Kind> scalar_kind(ft::TypeKind k) {
  switch (k) {
    case ft::TK_BOOLEAN: return Kind::kBool;
    case ft::TK_BYTE: return Kind::kByte;
    case ft::TK_CHAR8: return Kind::kChar;
    case ft::TK_INT16: return Kind::kInt16;
    case ft::TK_INT32: return Kind::kInt32;
    case ft::TK_INT64: return Kind::kInt64;
    case ft::TK_UINT16: return Kind::kUint16;
    case ft::TK_UINT32: return Kind::kUint32;
    case ft::TK_UINT64: return Kind::kUint64;
    case ft::TK_FLOAT32: return Kind::kFloat32;
    case ft::TK_FLOAT64: return Kind::kFloat64;
    default: return std::nullopt;
  }
}

uint32_t size_of(Kind k) {
  switch (k) {
    case Kind::kBool: case Kind::kByte: case Kind::kChar: return 1;
    case Kind::kInt16: case Kind::kUint16: return 2;
    case Kind::kInt32: case Kind::kUint32: case Kind::kFloat32: return 4;
    case Kind::kInt64: case Kind::kUint64: case Kind::kFloat64: return 8;
  }
  return 1;
}

// XCDR1 aligns a primitive to its own size (8 at most), from the start of its stream.
uint32_t aligned(uint32_t offset, uint32_t size) { return (offset + size - 1) / size * size; }

ft::DynamicType_ptr resolve_alias(ft::DynamicType_ptr t) {
  while (t && t->get_kind() == ft::TK_ALIAS) t = t->get_descriptor()->get_base_type();
  return t;
}

template <class T>
T read(const uint8_t* p, bool swap) {
  T v;
  std::memcpy(&v, p, sizeof v);
  if (swap && sizeof v > 1) {
    uint8_t b[sizeof v];
    std::memcpy(b, &v, sizeof v);
    for (size_t i = 0; i < sizeof v / 2; ++i) std::swap(b[i], b[sizeof v - 1 - i]);
    std::memcpy(&v, b, sizeof v);
  }
  return v;
}

diagnostics::ScalarValue value_at(const uint8_t* p, Kind k, bool swap) {
  // The same alternatives flatten() gives (common/introspection/dynamic_fields.cpp).
  switch (k) {
    case Kind::kBool: return *p != 0;
    case Kind::kByte: return uint64_t{*p};
    case Kind::kChar: return std::string(1, static_cast<char>(*p));
    case Kind::kInt16: return int64_t{read<int16_t>(p, swap)};
    case Kind::kInt32: return int64_t{read<int32_t>(p, swap)};
    case Kind::kInt64: return int64_t{read<int64_t>(p, swap)};
    case Kind::kUint16: return uint64_t{read<uint16_t>(p, swap)};
    case Kind::kUint32: return uint64_t{read<uint32_t>(p, swap)};
    case Kind::kUint64: return uint64_t{read<uint64_t>(p, swap)};
    case Kind::kFloat32: return read<float>(p, swap);
    case Kind::kFloat64: return read<double>(p, swap);
  }
  return uint64_t{0};
}

}  // namespace

struct FixedLayoutBuilder {
  FixedLayout layout;
  uint32_t offset = 0;

  // Offsets from the end of the encapsulation header, where the payload's stream starts.
  bool add_scalar(Kind k, const std::string& path) {
    const uint32_t size = size_of(k);
    offset = aligned(offset, size);
    layout.columns_.push_back({path, k, offset});
    offset += size;
    return true;
  }

  bool add(const ft::DynamicType_ptr& raw_type, const std::string& path) {
    const ft::DynamicType_ptr type = resolve_alias(raw_type);
    if (!type) return false;
    if (const auto k = scalar_kind(type->get_kind())) return add_scalar(*k, path);
    if (type->get_kind() == ft::TK_ARRAY) {
      const ft::DynamicType_ptr element = type->get_descriptor()->get_element_type();
      const uint32_t count = type->get_total_bounds();
      for (uint32_t i = 0; i < count; ++i)
        if (!add(element, path + "[" + std::to_string(i) + "]")) return false;
      return true;
    }
    if (type->get_kind() == ft::TK_STRUCTURE) return add_struct(type, path);
    return false;  // strings, sequences, enums, unions, maps: their size or their text is per sample
  }

  bool add_struct(const ft::DynamicType_ptr& type, const std::string& prefix) {
    const ft::TypeDescriptor* d = type->get_descriptor();
    if (d->get_base_type() || d->annotation_is_mutable()) return false;
    std::map<ft::MemberId, ft::DynamicTypeMember*> members;  // by id: declaration order, as flatten() walks them
    type->get_all_members(members);
    for (const auto& [id, member] : members) {
      const std::string path = prefix.empty() ? member->get_name() : prefix + "." + member->get_name();
      const size_t first = layout.columns_.size();
      if (!add(member->get_descriptor()->get_type(), path)) return false;
      if (!member->get_descriptor()->annotation_is_key()) continue;
      if (!prefix.empty() || layout.columns_.size() != first + 1) layout.key_supported_ = false;  // nested or not scalar
      else layout.key_columns_.push_back(first);
    }
    return true;
  }
};

std::optional<FixedLayout> FixedLayout::of(const ft::DynamicType_ptr& type) {
  const ft::DynamicType_ptr t = resolve_alias(type);
  if (!t || t->get_kind() != ft::TK_STRUCTURE) return std::nullopt;
  FixedLayoutBuilder b;
  if (!b.add_struct(t, "") || b.layout.columns_.empty()) return std::nullopt;
  b.layout.size_ = b.offset;
  return std::move(b.layout);
}

bool FixedLayout::valid_payload(const std::vector<uint8_t>& bytes, bool& little) const {
  // The encapsulation: 0x0000 plain CDR big-endian, 0x0001 little-endian; the payload may be padded to 4 bytes.
  if (bytes.size() < 4 + size_ || bytes.size() > 4 + size_ + 8 || bytes[0] != 0 || bytes[1] > 1) return false;
  little = bytes[1] == 1;
  return true;
}

bool FixedLayout::key_hash(const std::vector<uint8_t>& bytes, uint8_t (&hash)[16]) const {
  bool little = false;
  if (key_columns_.empty() || !key_supported_ || !valid_payload(bytes, little)) return false;
  uint8_t key[16] = {};
  uint32_t at = 0;
  for (size_t i : key_columns_) {
    const Column& c = columns_[i];
    const uint32_t size = size_of(c.kind);
    at = aligned(at, size);  // the key's own big-endian stream
    if (at + size > sizeof key) return false;  // over 16 bytes: the writer hashed it by MD5
    const uint8_t* src = bytes.data() + 4 + c.offset;
    for (uint32_t b = 0; b < size; ++b) key[at + b] = little ? src[size - 1 - b] : src[b];
    at += size;
  }
  std::memcpy(hash, key, sizeof key);
  return true;
}

bool FixedLayout::decode(const std::vector<uint8_t>& bytes, diagnostics::Fields& out) const {
  bool little = false;
  if (!valid_payload(bytes, little)) return false;
  const bool swap = little != (__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__);
  const uint8_t* body = bytes.data() + 4;
  const bool same_shape = out.size() == columns_.size() && (out.empty() || out.front().path == columns_.front().path);
  if (!same_shape) {
    out.clear();
    out.reserve(columns_.size());
    for (const auto& c : columns_) out.push_back({c.path, value_at(body + c.offset, c.kind, swap)});
    return true;
  }
  for (size_t i = 0; i < columns_.size(); ++i) out[i].value = value_at(body + columns_[i].offset, columns_[i].kind, swap);
  return true;
}

}  // namespace mf::introspection
