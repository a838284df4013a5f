#pragma once
// A participant that watches a domain: its discovery graph, the topic table, and a reader (a TopicTap) on every
// selected topic whose writers' type is known. The spy and the recorder are both built on it.
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "common/config/topic_table.pb.h"
#include "common/diagnostics/topic_pattern.hpp"
#include "common/dds/participant.hpp"
#include "common/introspection/domain_graph.hpp"
#include "common/introspection/topic_tap.hpp"

namespace mf::introspection {

struct ObserverOptions {
  dds::ParticipantOptions participant;
  std::filesystem::path topic_table;  // empty: config::default_topic_table_file()
  double type_wait_s = 1.0;           // how long a writer that announced a type gets before compiled-in is used
  int history_depth = 1000;           // per tap reader
};

class DomainObserver {
 public:
  // Throws (config::ConfigError, dds::DdsError) naming what is wrong.
  explicit DomainObserver(const ObserverOptions& options);
  ~DomainObserver();
  DomainObserver(const DomainObserver&) = delete;
  DomainObserver& operator=(const DomainObserver&) = delete;

  // Taps every topic the pattern selects that has a writer and a known type and is not tapped yet; returns the
  // topics newly tapped.
  std::vector<std::string> tap_topics(const diagnostics::TopicPattern& pattern);
  // Taps one topic now (the type must be known); nullptr if it cannot be yet.
  TopicTap* tap(const std::string& topic);

  // Every tap made from now on starts with the consumer this returns for its topic (none if it returns {}).
  void set_consumer_factory(std::function<TopicTap::Consumer(const std::string& topic)> factory) {
    consumer_factory_ = std::move(factory);
  }

  // Calls fn(topic, tap) for every tap, under the taps' lock.
  void for_each_tap(const std::function<void(const std::string&, TopicTap&)>& fn) const;
  TopicTap* find_tap(const std::string& topic) const;

  const DomainGraph& graph() const { return *graph_; }
  const config::TopicTable& table() const { return table_; }
  const config::TopicEntry* table_entry(const std::string& topic) const;
  // The reader profile's deadline of a table topic; 0 when it has none.
  double table_deadline_s(const std::string& topic) const;
  dds::Participant& participant() { return *participant_; }

 private:
  TopicTap* tap_locked(const std::string& topic, const std::string& type_name);

  ObserverOptions options_;
  config::TopicTable table_;
  std::unique_ptr<DomainGraph> graph_;
  std::unique_ptr<dds::Participant> participant_;
  std::map<std::string, double> deadline_s_;
  std::function<TopicTap::Consumer(const std::string&)> consumer_factory_;
  mutable std::mutex taps_mutex_;
  std::map<std::string, std::unique_ptr<TopicTap>> taps_;
};

}  // namespace mf::introspection
