#include "common/diagnostics/csv_log.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace mf::diagnostics {
namespace {

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

bool same_columns(const std::vector<std::string>& columns, const Fields& fields) {
  if (columns.size() != fields.size()) return false;
  for (size_t i = 0; i < fields.size(); ++i)
    if (columns[i] != fields[i].path) return false;
  return true;
}

}  // namespace

std::string topic_file_stem(const std::string& topic) {
  std::string stem = topic;
  for (char& c : stem)
    if (c == '/' || c == ' ') c = '_';
  return stem;
}

CsvLog::CsvLog(std::filesystem::path directory, uint64_t max_file_bytes)
    : directory_(std::move(directory)), max_file_bytes_(max_file_bytes) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec) throw std::runtime_error("cannot create recording directory " + directory_.string() + ": " + ec.message());
}

CsvLog::~CsvLog() { flush(); }

void CsvLog::open_part(const std::string& topic, TopicFile& file, const Fields& fields) {
  if (file.out.is_open()) {
    file.out.close();
    ++file.part;
  }
  const std::string stem = topic_file_stem(topic);
  const auto path = directory_ / (file.part == 0 ? stem + ".csv" : fmt::format("{}.{}.csv", stem, file.part));
  file.out.open(path, std::ios::out | std::ios::trunc);
  if (!file.out) throw std::runtime_error("cannot write " + path.string());
  written_.push_back(path);
  file.columns.clear();
  std::string header;
  for (const char* c : kCsvMetaColumns) header += std::string(header.empty() ? "" : ",") + c;
  for (const Field& f : fields) {
    header += "," + csv_cell(f.path);
    file.columns.push_back(f.path);
  }
  header += "\n";
  file.out << header;
  file.bytes = header.size();
}

void CsvLog::write(const std::string& topic, const SampleMeta& meta, const Fields& fields) {
  TopicFile& file = files_[topic];
  if (!file.out.is_open() || !same_columns(file.columns, fields) ||
      (max_file_bytes_ > 0 && file.bytes >= max_file_bytes_))
    open_part(topic, file, fields);
  std::string row = fmt::format("{},{},{},{}", meta.source_ns, meta.reception_ns, meta.writer, meta.sequence);
  for (const Field& f : fields) {
    row += ',';
    row += csv_cell(value_text(f.value));
  }
  row += '\n';
  file.out << row;
  if (!file.out) throw std::runtime_error("write failed on the recording of " + topic + " in " + directory_.string());
  file.bytes += row.size();
  ++file.rows;
}

void CsvLog::flush() {
  for (auto& [topic, file] : files_)
    if (file.out.is_open()) file.out.flush();
}

uint64_t CsvLog::rows(const std::string& topic) const {
  auto it = files_.find(topic);
  return it == files_.end() ? 0 : it->second.rows;
}

std::vector<std::filesystem::path> CsvLog::files() const { return written_; }

std::vector<std::string> CsvLog::topics() const {
  std::vector<std::string> out;
  for (const auto& [topic, file] : files_) out.push_back(topic);
  return out;
}

std::vector<std::string> CsvLog::columns(const std::string& topic) const {
  auto it = files_.find(topic);
  return it == files_.end() ? std::vector<std::string>{} : it->second.columns;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') { cells.back() += '"'; ++i; }
      else if (c == '"') quoted = false;
      else cells.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.emplace_back();
    } else if (c != '\r' && c != '\n') {
      cells.back() += c;
    }
  }
  return cells;
}

}  // namespace mf::diagnostics
