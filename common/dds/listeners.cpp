#include "common/dds/listeners.hpp"

#include <fmt/format.h>

#include "common/dds/clock.hpp"

namespace mf::dds {
namespace fdds = eprosima::fastdds::dds;

namespace {
void post(EventSink* sink, EventSeverity severity, EventKind kind, const std::string& topic, uint64_t count,
          std::string text) {
  if (!sink) return;
  EventRecord e;
  e.severity = severity;
  e.kind = kind;
  e.topic = topic;
  e.count = count;
  e.text = std::move(text);
  e.measured_ns = wall_ns();
  sink->post(std::move(e));
}
}  // namespace

void WriterHealthListener::on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& status) {
  health_.matched.store(status.current_count);
  if (gate_) gate_->open();
}

void WriterHealthListener::on_offered_deadline_missed(fdds::DataWriter*, const fdds::OfferedDeadlineMissedStatus& status) {
  health_.deadline_missed.store(static_cast<uint64_t>(status.total_count));
  if (!deadline_events_.load() || !deadline_reports_.allow(wall_ns())) return;
  post(events_, EventSeverity::kWarning, EventKind::kDeadlineMissed, topic_, static_cast<uint64_t>(status.total_count),
       fmt::format("writer missed its offered deadline on {} ({} times)", topic_, status.total_count));
}

void WriterHealthListener::on_offered_incompatible_qos(fdds::DataWriter*, const fdds::OfferedIncompatibleQosStatus& status) {
  health_.incompatible_qos.store(static_cast<uint64_t>(status.total_count));
  post(events_, EventSeverity::kError, EventKind::kGeneric, topic_, static_cast<uint64_t>(status.total_count),
       fmt::format("a reader of {} requested QoS this writer does not offer (policy id {})", topic_,
                   status.last_policy_id));
}

void WriterHealthListener::on_liveliness_lost(fdds::DataWriter*, const fdds::LivelinessLostStatus& status) {
  health_.liveliness_lost.store(static_cast<uint64_t>(status.total_count));
  post(events_, EventSeverity::kWarning, EventKind::kLivelinessLost, topic_, static_cast<uint64_t>(status.total_count),
       fmt::format("writer of {} failed to assert its liveliness", topic_));
}

void ReaderHealthListener::on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& status) {
  health_.matched.store(status.current_count);
}

void ReaderHealthListener::on_requested_deadline_missed(fdds::DataReader*,
                                                        const fdds::RequestedDeadlineMissedStatus& status) {
  deadline_missed(static_cast<uint64_t>(status.total_count));
}

void ReaderHealthListener::deadline_missed(uint64_t total) {
  health_.deadline_missed.store(total);
  if (!deadline_events_.load() || !deadline_reports_.allow(wall_ns())) return;
  post(events_, EventSeverity::kWarning, EventKind::kDeadlineMissed, topic_, total,
       fmt::format("no sample on {} within its deadline ({} misses)", topic_, total));
}

void ReaderHealthListener::on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& status) {
  if (status.not_alive_count_change > 0) {
    const uint64_t total = health_.liveliness_lost.fetch_add(static_cast<uint64_t>(status.not_alive_count_change)) +
                           static_cast<uint64_t>(status.not_alive_count_change);
    post(events_, EventSeverity::kWarning, EventKind::kLivelinessLost, topic_, total,
         fmt::format("a writer of {} lost its liveliness ({} alive)", topic_, status.alive_count));
  }
  if (status.alive_count_change > 0)
    health_.liveliness_regained.fetch_add(static_cast<uint64_t>(status.alive_count_change));
}

void ReaderHealthListener::on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& status) {
  health_.samples_lost.store(static_cast<uint64_t>(status.total_count));
  if (!report_lost_ || !lost_reports_.allow(wall_ns())) return;
  post(events_, EventSeverity::kWarning, EventKind::kSampleLost, topic_, static_cast<uint64_t>(status.total_count),
       fmt::format("samples lost on {} ({} in total)", topic_, status.total_count));
}

void ReaderHealthListener::on_sample_rejected(fdds::DataReader*, const fdds::SampleRejectedStatus& status) {
  health_.samples_rejected.store(static_cast<uint64_t>(status.total_count));
}

void ReaderHealthListener::on_requested_incompatible_qos(fdds::DataReader*,
                                                         const fdds::RequestedIncompatibleQosStatus& status) {
  health_.incompatible_qos.store(static_cast<uint64_t>(status.total_count));
  post(events_, EventSeverity::kError, EventKind::kGeneric, topic_, static_cast<uint64_t>(status.total_count),
       fmt::format("a writer of {} offers QoS incompatible with this reader (policy id {})", topic_,
                   status.last_policy_id));
}

}  // namespace mf::dds
