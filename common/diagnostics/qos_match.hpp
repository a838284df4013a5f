#pragma once
// Whether a discovered writer and reader of one topic match, by the rules of DDS 1.4 §2.2.3 (requested against
// offered), as Fast DDS 2.9 applies them (EDP::valid_matching): what the spy reports of a mixed network, where a
// foreign writer's QoS is not the one the floor's readers ask for (issue 25).
#include <string>
#include <vector>

namespace mf::diagnostics {

// DDS's liveliness kinds, in the order of their strength (offered must be at least the requested).
enum class LivelinessKind { kAutomatic = 0, kManualByParticipant = 1, kManualByTopic = 2 };

struct EndpointQos {
  bool reliable = false;
  bool transient_local = false;  // TRANSIENT_LOCAL or stronger
  double deadline_s = 0;         // 0: infinite
  bool exclusive_ownership = false;
  LivelinessKind liveliness = LivelinessKind::kAutomatic;
  double liveliness_lease_s = 0;  // 0: infinite
  std::vector<std::string> partitions;  // empty: the default partition
};

// "5 ms", "infinite" (0).
std::string period_text(double period_s);
// "automatic", "manual by participant", "manual by topic".
std::string liveliness_name(LivelinessKind kind);

// Why the writer does not match the reader, one reason per policy ("reliability: the reader asks for reliable,
// the writer offers best effort"); empty when they match.
std::vector<std::string> qos_mismatches(const EndpointQos& writer, const EndpointQos& reader);

}  // namespace mf::diagnostics
