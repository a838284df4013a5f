#pragma once
// The recorder's files: one CSV per topic in a directory, one column per scalar field (arrays flattened as
// name[i]) after the source and reception timestamps, the writer and its sequence number. Files rotate by size
// (mf_pose.csv, mf_pose.1.csv, ...), each with its header. Values are written in their shortest round-trip form,
// so reading a file back gives exactly the values that were written.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/diagnostics/fields.hpp"

namespace mf::diagnostics {

struct SampleMeta {
  int64_t source_ns = 0;      // the writer's source timestamp
  int64_t reception_ns = 0;   // when this process received it
  std::string writer;         // the writer's GUID, as text
  uint64_t sequence = 0;      // the sample's sequence number from that writer
};

inline constexpr const char* kCsvMetaColumns[] = {"source_timestamp_ns", "reception_timestamp_ns", "writer_guid",
                                                  "sequence"};

class CsvLog {
 public:
  // max_file_bytes: rotate a topic's file once it has grown past this; 0 = never.
  CsvLog(std::filesystem::path directory, uint64_t max_file_bytes);
  ~CsvLog();

  // Throws std::runtime_error naming the file when it cannot be opened or written.
  void write(const std::string& topic, const SampleMeta& meta, const Fields& fields);
  void flush();

  uint64_t rows(const std::string& topic) const;
  std::vector<std::string> topics() const;
  // The field paths of the topic's current file (its header after the meta columns).
  std::vector<std::string> columns(const std::string& topic) const;
  std::vector<std::filesystem::path> files() const;  // every file written, in order
  const std::filesystem::path& directory() const { return directory_; }

 private:
  struct TopicFile {
    std::ofstream out;
    std::vector<std::string> columns;  // field paths of the current file's header
    uint64_t bytes = 0;
    int part = 0;
    uint64_t rows = 0;
  };
  void open_part(const std::string& topic, TopicFile& file, const Fields& fields);

  std::filesystem::path directory_;
  uint64_t max_file_bytes_;
  std::map<std::string, TopicFile> files_;
  std::vector<std::filesystem::path> written_;
};

// "mf/controller/status" -> "mf_controller_status"
std::string topic_file_stem(const std::string& topic);

// One CSV line split into cells (RFC 4180 quoting), for reading a recording back.
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace mf::diagnostics
