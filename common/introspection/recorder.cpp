#include "common/introspection/recorder.hpp"

#include <algorithm>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "common/dds/clock.hpp"
#include "common/dds/topics.hpp"
#include "common/diagnostics/column_units.hpp"
#include "common/translate/enum_legend.hpp"

namespace mf::introspection {

Recorder::Recorder(const RecorderOptions& options) : options_(options), observer_(options.observer) {
  if (options.format != "csv")
    throw std::runtime_error("--format " + options.format + " is not supported yet (csv is)");
  // Attached as each reader is made, so that no sample arrives before the recorder listens: the planner's state
  // included, whose transient-local history may say a run is already logging.
  observer_.set_consumer_factory([this](const std::string& topic) -> TopicTap::Consumer {
    const bool record = options_.topics.matches(topic);
    const bool run_state = options_.on_run && topic == dds::kPlannerStateTopic.name;
    if (!record && !run_state) return {};
    if (record) {
      std::lock_guard lock(mutex_);
      recorded_.insert(topic);
    }
    return [this, topic, record, run_state](const diagnostics::SampleMeta& meta, const diagnostics::Fields& f) {
      if (run_state) on_planner_state(f);
      if (record) on_sample(topic, meta, f);
    };
  });
  if (!options.on_run) {
    log_ = std::make_unique<diagnostics::CsvLog>(options.out_dir, options.max_file_bytes);
    return;
  }
  if (!observer_.tap(std::string(dds::kPlannerStateTopic.name)))
    throw std::runtime_error("--on-run: cannot read mf/planner/state (type not known)");
}

Recorder::~Recorder() { close(); }

void Recorder::on_planner_state(const diagnostics::Fields& fields) {
  const auto* log_run = diagnostics::find_field(fields, "log_run");
  const auto* run_id = diagnostics::find_field(fields, "run_id");
  if (!log_run || !run_id) return;
  const bool on = diagnostics::value_number(log_run->value) != 0;
  const auto id = static_cast<uint64_t>(diagnostics::value_number(run_id->value));
  std::lock_guard lock(mutex_);
  if (on && (!log_ || id != current_run_)) {
    current_run_ = id;
    if (log_) write_sidecars(*log_);
    log_ = std::make_unique<diagnostics::CsvLog>(options_.out_dir / fmt::format("run-{}", id), options_.max_file_bytes);
    ++runs_started_;
  } else if (!on && log_) {
    write_sidecars(*log_);
    log_.reset();  // flushes and closes
  }
}

void Recorder::on_sample(const std::string& topic, const diagnostics::SampleMeta& meta,
                         const diagnostics::Fields& fields) {
  std::lock_guard lock(mutex_);
  if (!log_) return;
  log_->write(topic, meta, fields);
  ++totals_[topic].rows;
}

void Recorder::poll() {
  observer_.tap_topics(options_.topics);
  std::lock_guard lock(mutex_);
  if (log_) log_->flush();
}

std::map<std::string, uint64_t> Recorder::dropped_by_topic() const {
  std::map<std::string, uint64_t> out;
  const int64_t now = dds::wall_ns();
  observer_.for_each_tap([&](const std::string& topic, TopicTap& tap) {
    // The sequence gaps the tap counted and DDS's SAMPLE_LOST are the same samples seen twice: the larger of them.
    out[topic] = std::max<uint64_t>(tap.stats(now).lost, tap.health().samples_lost) + tap.undecodable();
  });
  return out;
}

std::map<std::string, TopicRecord> Recorder::totals() const {
  std::map<std::string, TopicRecord> out;
  std::set<std::string> recorded;
  {
    std::lock_guard lock(mutex_);
    out = totals_;
    recorded = recorded_;
  }
  for (const auto& [topic, dropped] : dropped_by_topic())
    if (recorded.count(topic)) out[topic].dropped = dropped;
  return out;
}

void Recorder::write_sidecars(const diagnostics::CsvLog& log) const {
  const auto dropped = dropped_by_topic();
  for (const std::string& topic : log.topics()) {
    const std::string stem = diagnostics::topic_file_stem(topic);
    nlohmann::json meta;
    meta["topic"] = topic;
    meta["rows"] = log.rows(topic);
    meta["dropped"] = dropped.count(topic) ? dropped.at(topic) : 0;
    meta["files"] = nlohmann::json::array();
    for (const auto& f : log.files())
      if (f.filename().string().rfind(stem + ".", 0) == 0) meta["files"].push_back(f.filename().string());
    auto& columns = meta["columns"] = nlohmann::json::array();
    for (const char* c : diagnostics::kCsvMetaColumns)
      columns.push_back({{"name", c}, {"unit", diagnostics::column_unit(c)}});
    for (const std::string& c : log.columns(topic)) {
      nlohmann::json col{{"name", c}, {"unit", diagnostics::column_unit(c)}};
      if (const std::string legend = translate::enum_legend(topic, c); !legend.empty()) col["legend"] = legend;
      columns.push_back(std::move(col));
    }
    std::ofstream(log.directory() / (stem + ".meta.json")) << meta.dump(2) << "\n";
  }
}

std::string Recorder::summary() const {
  std::string text;
  for (const auto& [topic, t] : totals())
    text += fmt::format("{}: {} samples written, {} dropped\n", topic, t.rows, t.dropped);
  return text.empty() ? "no topic recorded\n" : text;
}

void Recorder::close() {
  std::lock_guard lock(mutex_);
  if (log_) write_sidecars(*log_);
  log_.reset();
}

}  // namespace mf::introspection
