#pragma once
// The recorder's core: every selected topic to CSV (common/diagnostics/csv_log.hpp), one file per topic, counting
// what was written and what was dropped (samples the writers wrote that did not arrive here). With `on_run`, files
// are written only while the planner's "log this run" flag (mf/planner/state log_run, §3.2's Log Path) is set, one
// directory per run (run-<run_id>/).
#include <atomic>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "common/diagnostics/csv_log.hpp"
#include "common/diagnostics/topic_pattern.hpp"
#include "common/introspection/domain_observer.hpp"

namespace mf::introspection {

struct RecorderOptions {
  ObserverOptions observer;
  diagnostics::TopicPattern topics;
  std::filesystem::path out_dir;
  uint64_t max_file_bytes = 256ull << 20;
  bool on_run = false;
  std::string format = "csv";  // the only one so far; the recorder says so for any other
};

struct TopicRecord {
  uint64_t rows = 0;
  uint64_t dropped = 0;  // sequence gaps, samples DDS reported lost, and samples whose bytes did not decode
};

class Recorder {
 public:
  // Throws std::runtime_error naming what is wrong (format, directory, DDS set-up).
  explicit Recorder(const RecorderOptions& options);
  ~Recorder();

  // Taps newly discovered topics; call periodically (off any real-time path).
  void poll();
  std::map<std::string, TopicRecord> totals() const;
  // One line per topic: rows written and dropped.
  std::string summary() const;
  int runs_started() const { return runs_started_.load(); }
  // Flushes and closes the current files.
  void close();

 private:
  void on_sample(const std::string& topic, const diagnostics::SampleMeta& meta, const diagnostics::Fields& fields);
  void on_planner_state(const diagnostics::Fields& fields);
  // Beside each topic's CSV, <stem>.meta.json: rows, drops (counted once), files, and every column's unit and, for
  // an enumerated one, what its numbers mean. Under mutex_, before `log` closes.
  void write_sidecars(const diagnostics::CsvLog& log) const;
  std::map<std::string, uint64_t> dropped_by_topic() const;  // takes no lock of the recorder's

  RecorderOptions options_;
  mutable std::mutex mutex_;
  std::unique_ptr<diagnostics::CsvLog> log_;  // null between runs in on_run mode
  std::map<std::string, TopicRecord> totals_;
  std::set<std::string> recorded_;  // topics with the recording consumer
  std::atomic<int> runs_started_{0};
  uint64_t current_run_ = 0;
  // Last, so that it goes first: its taps' threads call on_sample and on_planner_state, which use everything above
  // (the spy crashed at exit on the same order).
  DomainObserver observer_;
};

}  // namespace mf::introspection
