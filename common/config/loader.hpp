#pragma once
// Loading an installation: Protobuf text format, validated against the bounds declared in the schema.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/config/magfloor_config.pb.h"
#include "common/config/topic_table.pb.h"

namespace mf::config {

// The first mistake in a file: where it is and which field. what() is "file:line:column: field: message".
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, int column, std::string field, std::string message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }          // 1-based; 0 when the mistake has no line (a missing field)
  int column() const { return column_; }      // 1-based
  const std::string& field() const { return field_; }  // path, e.g. "stator.sections[1].rows"
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string field_;
  std::string message_;
};

// Parses and validates; `file_label` names the source in errors. Throws ConfigError.
Installation parse_installation(std::string_view text, const std::string& file_label);

// Reads, parses and validates a file. Throws ConfigError (an unreadable file is one, at line 0).
Installation load_installation_file(const std::filesystem::path& file);

// deploy/config/<name>.textproto under the first of `config_dirs` that has it. Throws ConfigError if none does.
std::filesystem::path find_installation(std::string_view name, const std::vector<std::filesystem::path>& config_dirs);

// The config directories a process searches: $MAGFLOOR_CONFIG_DIR, then <root>/deploy/config for the source
// root the binary was built from.
std::vector<std::filesystem::path> default_config_dirs();

// deploy/topics.textproto (common/config/topic_table.proto): $MAGFLOOR_TOPIC_TABLE, else the source tree's.
std::filesystem::path default_topic_table_file();
// Throws ConfigError naming the file and line when it is missing or does not parse.
TopicTable load_topic_table(const std::filesystem::path& file);

}  // namespace mf::config
