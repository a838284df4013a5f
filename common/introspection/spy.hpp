#pragma once
// The spy's core: a participant that watches a domain and answers Fast DDS Spy's commands (participants, writers,
// readers, topics, show) plus health against deploy/topics.textproto. The magfloor-spy binary is its shell
// (command line, prompt); tests drive it through that binary.
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/diagnostics/content_filter.hpp"
#include "common/diagnostics/installation_topics.hpp"
#include "common/diagnostics/topic_health.hpp"
#include "common/diagnostics/topic_pattern.hpp"
#include "common/dds/participant.hpp"
#include "common/introspection/domain_observer.hpp"

namespace mf::introspection {

class SpyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using SpyOptions = ObserverOptions;

struct TopicRow {
  TopicSummary summary;
  bool tapped = false;
  std::string type_source;  // "discovered", "compiled-in", or "unknown"
  diagnostics::StreamSnapshot stream;
};

struct HealthRow {
  diagnostics::TopicExpectation expected;
  diagnostics::TopicObservation observed;
  diagnostics::TopicVerdict verdict;
  std::map<std::string, uint64_t> deadline_missed_by_source;  // what each service reported on mf/events
};

class Spy {
 public:
  explicit Spy(const SpyOptions& options);
  ~Spy();
  Spy(const Spy&) = delete;
  Spy& operator=(const Spy&) = delete;

  void set_topic_filter(diagnostics::TopicPattern pattern) { topic_filter_ = std::move(pattern); }
  void set_content_filter(diagnostics::ContentFilter filter) { content_filter_ = std::move(filter); }
  const diagnostics::TopicPattern& topic_filter() const { return topic_filter_; }
  const diagnostics::ContentFilter& content_filter() const { return content_filter_; }

  std::string participants_text(bool json) const;
  std::string endpoints_text(bool writers, bool json) const;
  // Every writer and reader of a topic that discovered each other but whose QoS do not match, with each reason.
  std::string mismatches_text(bool json) const;
  // Subscribes to every selected topic whose type is known (discovered, else compiled in) and not yet tapped.
  void tap_topics();
  std::vector<TopicRow> topic_rows() const;
  std::string topics_text(bool verbose, bool json) const;

  // Prints samples of `topic` ("all": every selected topic) that pass the content filter, until `count` are
  // printed (0: no limit) or keep_going() returns false. Throws SpyError if no such topic is known.
  size_t show(const std::string& topic, size_t count, bool json, const std::function<bool()>& keep_going,
              std::ostream& out);

  std::vector<HealthRow> health_rows() const;
  std::string health_text(bool json) const;

  const DomainGraph& graph() const { return observer_.graph(); }

 private:
  void watch_events();
  // The expectations of the installation the supervisor announced (mf/system/installation), if its file is here.
  const diagnostics::InstallationTopics* installation_topics() const;

  diagnostics::TopicPattern topic_filter_;
  diagnostics::ContentFilter content_filter_;
  struct EventCounts {
    uint64_t deadline_missed = 0, liveliness = 0, lost = 0;
  };
  mutable std::mutex events_mutex_;
  std::map<std::string, std::map<std::string, EventCounts>> events_by_topic_;  // topic -> source -> counts
  std::string installation_name_;  // under events_mutex_
  mutable std::string topics_for_;
  mutable std::optional<diagnostics::InstallationTopics> installation_topics_;
  // Last, so that it goes first: its taps' threads run the consumers above (mf/events into events_by_topic_), and
  // must stop before what they write to is gone (a spy that exited while events came in crashed in one).
  DomainObserver observer_;
};

}  // namespace mf::introspection
