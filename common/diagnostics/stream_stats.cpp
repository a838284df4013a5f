#include "common/diagnostics/stream_stats.hpp"

#include <algorithm>

namespace mf::diagnostics {

void StreamStats::on_sample(int64_t reception_ns, int64_t source_ns, const std::array<uint8_t, 16>& writer,
                            uint64_t sequence, const std::array<uint8_t, 16>& instance) {
  std::lock_guard lock(mutex_);
  ++received_;
  last_ns_ = reception_ns;
  auto [it, first] = last_sequence_.try_emplace(writer, sequence);
  if (!first) {
    if (sequence > it->second + 1) lost_ += sequence - it->second - 1;
    if (sequence > it->second) it->second = sequence;
  }
  arrivals_.push_back({reception_ns, source_ns, instance, writer, sequence});
  trim(reception_ns);
}

void StreamStats::trim(int64_t now_ns) const {
  while (head_ < arrivals_.size() && arrivals_[head_].t_ns < now_ns - window_ns_) ++head_;
  if (head_ > 4096 && head_ * 2 > arrivals_.size()) {
    arrivals_.erase(arrivals_.begin(), arrivals_.begin() + static_cast<std::ptrdiff_t>(head_));
    head_ = 0;
  }
}

StreamSnapshot StreamStats::snapshot(int64_t now_ns) const {
  std::lock_guard lock(mutex_);
  trim(now_ns);
  StreamSnapshot s;
  s.received = received_;
  s.lost = lost_;
  s.writers_seen = last_sequence_.size();
  // A sample stamped after `now` (taken on another thread meanwhile) is 0 s old.
  s.age_s = last_ns_ < 0 ? -1 : static_cast<double>(std::max<int64_t>(now_ns - last_ns_, 0)) * 1e-9;
  // Per writer: the sequence numbers it advanced by over the time its own clock says that took. A writer silent
  // for longer than two of its periods has that silence added, so that a stopped stream's rate falls.
  struct Span {
    int64_t first_src, last_src, last_rx;
    uint64_t first_seq, last_seq;
  };
  std::map<std::array<uint8_t, 16>, Span> spans;
  for (size_t i = head_; i < arrivals_.size(); ++i) {
    const Arrival& a = arrivals_[i];
    auto [it, fresh] = spans.try_emplace(a.writer, Span{a.source_ns, a.source_ns, a.t_ns, a.sequence, a.sequence});
    if (!fresh && a.sequence > it->second.last_seq) {
      it->second.last_seq = a.sequence;
      it->second.last_src = a.source_ns;
      it->second.last_rx = a.t_ns;
    }
  }
  for (const auto& [writer, span] : spans) {
    if (span.last_seq <= span.first_seq || span.last_src <= span.first_src) continue;
    const double samples = static_cast<double>(span.last_seq - span.first_seq);
    const double written_s = static_cast<double>(span.last_src - span.first_src) * 1e-9;
    const double silent_s = static_cast<double>(now_ns - span.last_rx) * 1e-9 - 2 * written_s / samples;
    s.rate_hz += samples / (written_s + std::max(silent_s, 0.0));
  }
  std::set<std::array<uint8_t, 16>> keys;
  for (size_t i = head_; i < arrivals_.size(); ++i) keys.insert(arrivals_[i].instance);
  s.instances = keys.size();
  return s;
}

}  // namespace mf::diagnostics
