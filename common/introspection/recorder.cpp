#include "common/introspection/recorder.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "common/dds/clock.hpp"
#include "common/dds/topics.hpp"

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
    log_ = std::make_unique<diagnostics::CsvLog>(options_.out_dir / fmt::format("run-{}", id), options_.max_file_bytes);
    ++runs_started_;
  } else if (!on && log_) {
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

std::map<std::string, TopicRecord> Recorder::totals() const {
  std::map<std::string, TopicRecord> out;
  std::set<std::string> recorded;
  {
    std::lock_guard lock(mutex_);
    out = totals_;
    recorded = recorded_;
  }
  const int64_t now = dds::wall_ns();
  observer_.for_each_tap([&](const std::string& topic, TopicTap& tap) {
    if (!recorded.count(topic)) return;
    // The sequence gaps the tap counted and DDS's SAMPLE_LOST are the same samples seen twice: the larger of them.
    out[topic].dropped = std::max<uint64_t>(tap.stats(now).lost, tap.health().samples_lost) + tap.undecodable();
  });
  return out;
}

std::string Recorder::summary() const {
  std::string text;
  for (const auto& [topic, t] : totals())
    text += fmt::format("{}: {} samples written, {} dropped\n", topic, t.rows, t.dropped);
  return text.empty() ? "no topic recorded\n" : text;
}

void Recorder::close() {
  std::lock_guard lock(mutex_);
  log_.reset();
}

}  // namespace mf::introspection
