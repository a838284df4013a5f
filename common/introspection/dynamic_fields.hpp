#pragma once
// The translation from a Fast DDS DynamicData sample (any type, discovered or compiled in) to flattened fields.
#include <string>

#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicTypePtr.h>

#include "common/diagnostics/fields.hpp"

namespace mf::introspection {

// Appends every scalar of `data` (of type `type`) to `out`, in declaration order, paths under `prefix`. Enums are
// their enumerator's name; members of kinds the spy cannot print (maps, unions, bitsets) are "<kind unsupported>".
void flatten(eprosima::fastrtps::types::DynamicData& data, const eprosima::fastrtps::types::DynamicType_ptr& type,
             diagnostics::Fields& out, const std::string& prefix = "");

}  // namespace mf::introspection
