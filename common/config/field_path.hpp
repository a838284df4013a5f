#pragma once
// Which field of a text-format file sits at a position: the dotted path with repeated indices
// ("stator.sections[1].rows"), found by scanning the text against the schema. Used to name the field of a
// syntax error, where the Protobuf parser only gives a line and column.
#include <string>
#include <string_view>

#include <google/protobuf/descriptor.h>

namespace mf::config {

// `line` and `column` are 1-based. Returns "" when the position is outside any field.
std::string field_path_at(std::string_view text, const google::protobuf::Descriptor* root, int line, int column);

}  // namespace mf::config
