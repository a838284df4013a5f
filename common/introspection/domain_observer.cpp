#include "common/introspection/domain_observer.hpp"

#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastrtps/types/DynamicDataFactory.h>
#include <fastrtps/types/DynamicTypeBuilderFactory.h>
#include <fastrtps/types/TypeObjectFactory.h>

#include "common/config/loader.hpp"
#include "common/dds/clock.hpp"
#include "common/introspection/id_text.hpp"

namespace mf::introspection {
namespace fdds = eprosima::fastdds::dds;
namespace ft = eprosima::fastrtps::types;

namespace {

// Fast DDS 2.9 makes these singletons on first use without a lock. Their first uses here are on other threads at
// once (the taps' threads, the receive threads asking a key, discovery resolving a type): two factories were made,
// one lost, and with it every DynamicData it held (LeakSanitizer, spy_churn_test). Made here, before any of them.
void make_dynamic_type_factories() {
  ft::TypeObjectFactory::get_instance();
  ft::DynamicTypeBuilderFactory::get_instance();
  ft::DynamicDataFactory::get_instance();
}

}  // namespace

DomainObserver::DomainObserver(const ObserverOptions& options) : options_(options) {
  make_dynamic_type_factories();
  table_ = config::load_topic_table(options.topic_table.empty() ? config::default_topic_table_file()
                                                                 : options.topic_table);
  graph_ = std::make_unique<DomainGraph>();
  dds::ParticipantOptions p = options.participant;
  p.listener = graph_.get();
  participant_ = std::make_unique<dds::Participant>(p);
  graph_->set_self(id_text(participant_->get()->guid().guidPrefix));
  for (const auto& t : table_.topic()) {
    // A stream's deadline is the table's, counted by its consumers (no DDS deadline on the streams' readers).
    if (t.deadline_s() > 0) {
      deadline_s_[t.name()] = t.deadline_s();
      continue;
    }
    fdds::DataReaderQos qos;
    if (participant_->subscriber()->get_datareader_qos_from_profile(t.reader_profile(), qos) != ReturnCode_t::RETCODE_OK)
      continue;
    if (const double deadline_s = period_s(qos.deadline().period); deadline_s > 0) deadline_s_[t.name()] = deadline_s;
  }
}

DomainObserver::~DomainObserver() {
  {
    std::lock_guard lock(taps_mutex_);
    taps_.clear();
  }
  participant_.reset();
}

const config::TopicEntry* DomainObserver::table_entry(const std::string& topic) const {
  for (const auto& t : table_.topic())
    if (t.name() == topic) return &t;
  return nullptr;
}

double DomainObserver::table_deadline_s(const std::string& topic) const {
  auto it = deadline_s_.find(topic);
  return it == deadline_s_.end() ? 0 : it->second;
}

TopicTap* DomainObserver::tap_locked(const std::string& topic, const std::string& type_name) {
  if (auto it = taps_.find(topic); it != taps_.end()) return it->second.get();
  const auto writers = graph_->writers_of(topic);
  const auto* entry = table_entry(topic);
  if (writers.empty() && !entry) return nullptr;  // nothing tells which QoS would match
  std::optional<TypeEntry> type = graph_->type(type_name);
  if (!type) return nullptr;
  if (type->source == TypeSource::kCompiledIn) {
    // Not verified by an announcement yet: give a writer that announces its type the time to have it discovered.
    for (const EndpointEntry& w : writers)
      if (w.has_type_object && dds::monotonic_ns() - w.first_seen_ns < static_cast<int64_t>(options_.type_wait_s * 1e9))
        return nullptr;
  }
  TapOptions tap_options;
  tap_options.history_depth = options_.history_depth;
  if (entry) tap_options.reader_profile = entry->reader_profile();
  auto qos = make_tap_qos(*participant_, topic, writers, tap_options);
  auto& slot = taps_[topic];
  slot = std::make_unique<TopicTap>(*participant_, topic, *type, qos,
                                    consumer_factory_ ? consumer_factory_(topic) : TopicTap::Consumer{});
  return slot.get();
}

TopicTap* DomainObserver::tap(const std::string& topic) {
  std::string type_name;
  if (const auto writers = graph_->writers_of(topic); !writers.empty()) type_name = writers.front().type_name;
  else if (const auto* entry = table_entry(topic)) type_name = entry->type();
  if (type_name.empty()) return nullptr;
  std::lock_guard lock(taps_mutex_);
  return tap_locked(topic, type_name);
}

std::vector<std::string> DomainObserver::tap_topics(const diagnostics::TopicPattern& pattern) {
  std::vector<std::string> tapped;
  graph_->resolve_pending(participant_->get());
  std::lock_guard lock(taps_mutex_);
  for (const TopicSummary& t : graph_->topics()) {
    if (!pattern.matches(t.name) || taps_.count(t.name) || t.writers == 0) continue;
    if (tap_locked(t.name, t.type_name)) tapped.push_back(t.name);
  }
  return tapped;
}

void DomainObserver::for_each_tap(const std::function<void(const std::string&, TopicTap&)>& fn) const {
  std::lock_guard lock(taps_mutex_);
  for (const auto& [name, tap] : taps_) fn(name, *tap);
}

TopicTap* DomainObserver::find_tap(const std::string& topic) const {
  std::lock_guard lock(taps_mutex_);
  auto it = taps_.find(topic);
  return it == taps_.end() ? nullptr : it->second.get();
}

}  // namespace mf::introspection
