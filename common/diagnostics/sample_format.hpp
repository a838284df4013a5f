#pragma once
// A flattened sample as a person reads it (YAML-like, nested by path, scalar arrays inline) or as JSON.
#include <string>

#include <nlohmann/json.hpp>

#include "common/diagnostics/fields.hpp"

namespace mf::diagnostics {

// Indented "name: value" lines; a run of scalar elements name[0..n] prints as "name: [a, b, ...]".
std::string yaml_text(const Fields& fields, int indent = 0);

// The same sample as a JSON object: structs as objects, arrays as arrays, NaN and infinities as strings.
nlohmann::json json_object(const Fields& fields);

}  // namespace mf::diagnostics
