#pragma once
// One sample of any topic, flattened: every scalar with its path ("pose.position_m[0]", "stamp.measurement_ns").
// The spy prints these, the recorder writes them as CSV columns, and content filters test them. Built from a
// DynamicData by common/dds/dynamic_fields.hpp; nothing here knows DDS.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace mf::diagnostics {

// float is kept apart from double so that a float prints in its own shortest round-trip form.
using ScalarValue = std::variant<bool, int64_t, uint64_t, float, double, std::string>;

struct Field {
  std::string path;   // members joined by '.', array and sequence elements as name[i]
  ScalarValue value;
};

using Fields = std::vector<Field>;

// The value as text: numbers in their shortest form that reads back to the same value, strings unquoted.
std::string value_text(const ScalarValue& value);

// Number for comparisons: bools as 0/1; NaN for strings.
double value_number(const ScalarValue& value);

// The field at that exact path, or nullptr.
const Field* find_field(const Fields& fields, const std::string& path);

}  // namespace mf::diagnostics
