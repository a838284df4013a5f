#include "common/config/loader.hpp"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/format.h>
#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include "common/config/field_path.hpp"
#include "common/config/validate.hpp"

#ifndef MAGFLOOR_SOURCE_ROOT
#define MAGFLOOR_SOURCE_ROOT "."
#endif

namespace mf::config {
namespace {

namespace pb = google::protobuf;

std::string format_error(const std::string& file, int line, int column, const std::string& field,
                         const std::string& message) {
  std::string where = file;
  if (line > 0) where += fmt::format(":{}:{}", line, column);
  return fmt::format("{}: {}{}", where, field.empty() ? "" : "field '" + field + "': ", message);
}

// Collects the parser's first error with its position.
class FirstError : public pb::io::ErrorCollector {
 public:
  void AddError(int line, pb::io::ColumnNumber column, const std::string& message) override {
    if (!has_) { line_ = line; column_ = column; message_ = message; has_ = true; }
  }
  void AddWarning(int, pb::io::ColumnNumber, const std::string&) override {}
  bool has() const { return has_; }
  int line() const { return line_ + 1; }
  int column() const { return column_ + 1; }
  const std::string& message() const { return message_; }

 private:
  bool has_ = false;
  int line_ = 0;
  int column_ = 0;
  std::string message_;
};

// The parser's wording, said in the user's terms.
std::string explain_parse_error(const std::string& raw) {
  static const std::regex no_field(R"re(Message type "([^"]+)" has no field named "([^"]+)"\.?)re");
  static const std::regex expected(R"re(Expected (integer|double|identifier|string)[^,]*, got: (.*))re");
  static const std::regex unknown_enum(R"re(Unknown enumeration value of "([^"]+)" for field "([^"]+)"\.?)re");
  static const std::regex non_repeated(R"re(Non-repeated field "([^"]+)" is specified multiple times\.?)re");
  std::smatch m;
  if (std::regex_match(raw, m, no_field)) return fmt::format("unknown field '{}' (not in {})", m[2].str(), m[1].str());
  if (std::regex_match(raw, m, expected)) return fmt::format("wrong type: expected {}, got {}", m[1].str(), m[2].str());
  if (std::regex_match(raw, m, unknown_enum)) return fmt::format("unknown value {}", m[1].str());
  if (std::regex_match(raw, m, non_repeated)) return "given more than once";
  return raw;
}

// The parser reports an unknown field after its name; point at the name itself.
int start_of_name_before(std::string_view text, int line, int column, const std::string& name) {
  size_t line_start = 0;
  for (int l = 1; l < line && line_start != std::string_view::npos; ++l) {
    line_start = text.find('\n', line_start);
    if (line_start != std::string_view::npos) ++line_start;
  }
  if (line_start == std::string_view::npos) return column;
  const std::string_view this_line = text.substr(line_start, text.find('\n', line_start) - line_start);
  const size_t at = this_line.rfind(name, static_cast<size_t>(std::max(column - 1, 0)));
  return at == std::string_view::npos ? column : static_cast<int>(at) + 1;
}

}  // namespace

ConfigError::ConfigError(std::string file, int line, int column, std::string field, std::string message)
    : std::runtime_error(format_error(file, line, column, field, message)),
      file_(std::move(file)), line_(line), column_(column), field_(std::move(field)), message_(std::move(message)) {}

Installation parse_installation(std::string_view text, const std::string& file_label) {
  Installation installation;
  pb::TextFormat::Parser parser;
  FirstError errors;
  pb::TextFormat::ParseInfoTree where;
  parser.RecordErrorsTo(&errors);
  parser.WriteLocationsTo(&where);
  const std::string owned(text);
  if (!parser.ParseFromString(owned, &installation)) {
    if (!errors.has()) throw ConfigError(file_label, 0, 0, "", "could not be parsed");
    std::string field = field_path_at(text, Installation::descriptor(), errors.line(), errors.column());
    static const std::regex no_field(R"re(Message type "[^"]+" has no field named "([^"]+)"\.?)re");
    std::smatch m;
    int column = errors.column();
    if (std::regex_match(errors.message(), m, no_field)) {
      column = start_of_name_before(text, errors.line(), column, m[1].str());
      // The path ends at the enclosing message; name the unknown field itself.
      const std::string unknown = m[1].str();
      const bool ends_with_unknown = field.size() >= unknown.size() &&
                                     field.compare(field.size() - unknown.size(), unknown.size(), unknown) == 0;
      if (!ends_with_unknown) field = field.empty() ? unknown : field + "." + unknown;
    }
    throw ConfigError(file_label, errors.line(), column, field, explain_parse_error(errors.message()));
  }
  validate_installation(installation, where, file_label);
  return installation;
}

Installation load_installation_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string(), 0, 0, "", "cannot be read (missing or not permitted)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_installation(buffer.str(), file.string());
}

std::filesystem::path find_installation(std::string_view name, const std::vector<std::filesystem::path>& config_dirs) {
  if (name.empty() || name.find('/') != std::string_view::npos || name.find("..") != std::string_view::npos)
    throw ConfigError(std::string(name), 0, 0, "", "is not an installation name (use --config for a file path)");
  std::string searched;
  for (const auto& dir : config_dirs) {
    const auto candidate = dir / (std::string(name) + ".textproto");
    if (std::filesystem::exists(candidate)) return candidate;
    searched += (searched.empty() ? "" : ", ") + dir.string();
  }
  throw ConfigError(std::string(name), 0, 0, "", fmt::format("no such installation (searched {})", searched));
}

std::vector<std::filesystem::path> default_config_dirs() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("MAGFLOOR_CONFIG_DIR"); env && *env) dirs.emplace_back(env);
  dirs.emplace_back(std::filesystem::path(MAGFLOOR_SOURCE_ROOT) / "deploy" / "config");
  return dirs;
}

std::filesystem::path default_topic_table_file() {
  if (const char* env = std::getenv("MAGFLOOR_TOPIC_TABLE"); env && *env) return env;
  return std::filesystem::path(MAGFLOOR_SOURCE_ROOT) / "deploy" / "topics.textproto";
}

TopicTable load_topic_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string(), 0, 0, "", "cannot be read (missing or not permitted)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  TopicTable table;
  pb::TextFormat::Parser parser;
  FirstError errors;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(buffer.str(), &table))
    throw ConfigError(file.string(), errors.line(), errors.column(), "", explain_parse_error(errors.message()));
  return table;
}

}  // namespace mf::config
