#include "common/diagnostics/qos_match.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace mf::diagnostics {
namespace {

// A period the writer offers is at most the one the reader requests (0 is infinite).
bool period_within(double offered_s, double requested_s) {
  if (requested_s <= 0) return true;
  return offered_s > 0 && offered_s <= requested_s;
}

// DDS partitions match when they share a name; the default partition is the empty name.
bool partitions_meet(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  const std::vector<std::string> default_partition{""};
  const auto& left = a.empty() ? default_partition : a;
  const auto& right = b.empty() ? default_partition : b;
  return std::any_of(left.begin(), left.end(),
                     [&](const std::string& p) { return std::find(right.begin(), right.end(), p) != right.end(); });
}

std::string partitions_text(const std::vector<std::string>& p) {
  return p.empty() ? "the default partition" : fmt::format("partitions {}", fmt::join(p, ", "));
}

}  // namespace

std::string period_text(double s) { return s > 0 ? fmt::format("{:g} ms", s * 1e3) : "infinite"; }

std::string liveliness_name(LivelinessKind kind) {
  switch (kind) {
    case LivelinessKind::kAutomatic: return "automatic";
    case LivelinessKind::kManualByParticipant: return "manual by participant";
    case LivelinessKind::kManualByTopic: return "manual by topic";
  }
  return "?";
}

std::vector<std::string> qos_mismatches(const EndpointQos& writer, const EndpointQos& reader) {
  std::vector<std::string> why;
  if (reader.reliable && !writer.reliable)
    why.push_back("reliability: the reader asks for reliable, the writer offers best effort");
  if (reader.transient_local && !writer.transient_local)
    why.push_back("durability: the reader asks for transient local, the writer offers volatile");
  if (reader.exclusive_ownership != writer.exclusive_ownership)
    why.push_back(fmt::format("ownership: the reader's is {}, the writer's {}",
                              reader.exclusive_ownership ? "exclusive" : "shared",
                              writer.exclusive_ownership ? "exclusive" : "shared"));
  if (!period_within(writer.deadline_s, reader.deadline_s))
    why.push_back(fmt::format("deadline: the reader asks for {}, the writer offers {}", period_text(reader.deadline_s),
                              period_text(writer.deadline_s)));
  if (static_cast<int>(writer.liveliness) < static_cast<int>(reader.liveliness))
    why.push_back(fmt::format("liveliness: the reader asks for {}, the writer offers {}",
                              liveliness_name(reader.liveliness), liveliness_name(writer.liveliness)));
  if (!period_within(writer.liveliness_lease_s, reader.liveliness_lease_s))
    why.push_back(fmt::format("liveliness lease: the reader asks for {}, the writer offers {}",
                              period_text(reader.liveliness_lease_s), period_text(writer.liveliness_lease_s)));
  if (!partitions_meet(writer.partitions, reader.partitions))
    why.push_back(fmt::format("partition: the reader is in {}, the writer in {}", partitions_text(reader.partitions),
                              partitions_text(writer.partitions)));
  return why;
}

}  // namespace mf::diagnostics
