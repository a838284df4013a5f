#include "common/introspection/dynamic_fields.hpp"

#include <map>

#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/DynamicTypeMember.h>
#include <fastrtps/types/MemberDescriptor.h>
#include <fastrtps/types/TypeDescriptor.h>

namespace mf::introspection {
namespace ft = eprosima::fastrtps::types;
using diagnostics::Fields;
using diagnostics::ScalarValue;

namespace {

bool is_basic(ft::TypeKind kind) {
  switch (kind) {
    case ft::TK_BOOLEAN: case ft::TK_BYTE: case ft::TK_INT16: case ft::TK_INT32: case ft::TK_INT64:
    case ft::TK_UINT16: case ft::TK_UINT32: case ft::TK_UINT64: case ft::TK_FLOAT32: case ft::TK_FLOAT64:
    case ft::TK_FLOAT128: case ft::TK_CHAR8: case ft::TK_STRING8: case ft::TK_ENUM:
      return true;
    default:
      return false;
  }
}

ScalarValue basic_value(ft::DynamicData& d, ft::MemberId id, ft::TypeKind kind) {
  switch (kind) {
    case ft::TK_BOOLEAN: return d.get_bool_value(id);
    case ft::TK_BYTE: return uint64_t{d.get_byte_value(id)};
    case ft::TK_INT16: return int64_t{d.get_int16_value(id)};
    case ft::TK_INT32: return int64_t{d.get_int32_value(id)};
    case ft::TK_INT64: return int64_t{d.get_int64_value(id)};
    case ft::TK_UINT16: return uint64_t{d.get_uint16_value(id)};
    case ft::TK_UINT32: return uint64_t{d.get_uint32_value(id)};
    case ft::TK_UINT64: return uint64_t{d.get_uint64_value(id)};
    case ft::TK_FLOAT32: return d.get_float32_value(id);
    case ft::TK_FLOAT64: return d.get_float64_value(id);
    case ft::TK_FLOAT128: return static_cast<double>(d.get_float128_value(id));
    case ft::TK_CHAR8: return std::string(1, d.get_char8_value(id));
    case ft::TK_STRING8: return d.get_string_value(id);
    case ft::TK_ENUM: {
      std::string name;
      if (d.get_enum_value(name, id) == ft::ReturnCode_t::RETCODE_OK) return name;
      uint32_t v = 0;
      d.get_enum_value(v, id);
      return uint64_t{v};
    }
    default: return std::string("<kind unsupported>");
  }
}

void flatten_value(ft::DynamicData& parent, ft::MemberId id, const ft::DynamicType_ptr& type, Fields& out,
                   const std::string& path);

void flatten_collection(ft::DynamicData& data, const ft::DynamicType_ptr& type, Fields& out, const std::string& path) {
  const ft::DynamicType_ptr element = type->get_descriptor()->get_element_type();
  const uint32_t count = type->get_kind() == ft::TK_ARRAY ? type->get_total_bounds() : data.get_item_count();
  for (uint32_t i = 0; i < count; ++i)  // a multi-dimensional array is printed flat, row-major
    flatten_value(data, i, element, out, path + "[" + std::to_string(i) + "]");
}

void flatten_value(ft::DynamicData& parent, ft::MemberId id, const ft::DynamicType_ptr& type, Fields& out,
                   const std::string& path) {
  ft::TypeKind kind = type->get_kind();
  ft::DynamicType_ptr resolved = type;
  while (kind == ft::TK_ALIAS) {  // typedefs: print the type they name
    resolved = resolved->get_descriptor()->get_base_type();
    kind = resolved->get_kind();
  }
  if (is_basic(kind)) {
    out.push_back({path, basic_value(parent, id, kind)});
    return;
  }
  if (kind != ft::TK_STRUCTURE && kind != ft::TK_ARRAY && kind != ft::TK_SEQUENCE) {
    out.push_back({path, std::string("<kind unsupported>")});
    return;
  }
  ft::DynamicData* child = parent.loan_value(id);
  if (!child) {
    out.push_back({path, std::string("<unreadable>")});
    return;
  }
  if (kind == ft::TK_STRUCTURE) flatten(*child, resolved, out, path);
  else flatten_collection(*child, resolved, out, path);
  parent.return_loaned_value(child);
}

}  // namespace

void flatten(ft::DynamicData& data, const ft::DynamicType_ptr& type, Fields& out, const std::string& prefix) {
  std::map<ft::MemberId, ft::DynamicTypeMember*> members;
  type->get_all_members(members);
  for (const auto& [id, member] : members) {
    const std::string path = prefix.empty() ? member->get_name() : prefix + "." + member->get_name();
    flatten_value(data, id, member->get_descriptor()->get_type(), out, path);
  }
}

}  // namespace mf::introspection
