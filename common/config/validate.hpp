#pragma once
// Validation of a parsed installation: the bounds declared as field options in magfloor_config.proto, then the
// rules that relate fields to each other. The first violation is thrown as a ConfigError with its line.
#include <string>

#include <google/protobuf/text_format.h>

#include "common/config/loader.hpp"

namespace mf::config {

void validate_installation(const Installation& installation, const google::protobuf::TextFormat::ParseInfoTree& where,
                           const std::string& file_label);

}  // namespace mf::config
