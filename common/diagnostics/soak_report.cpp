#include "common/diagnostics/soak_report.hpp"

#include <algorithm>
#include <ctime>

#include <fmt/format.h>

namespace mf::diagnostics {
namespace {

// hh:mm:ss.mmm local time, "-" for none.
std::string clock_text(int64_t ns) {
  if (ns <= 0) return "-";
  const time_t secs = static_cast<time_t>(ns / 1'000'000'000);
  tm t{};
  localtime_r(&secs, &t);
  return fmt::format("{:02}:{:02}:{:02}.{:03}", t.tm_hour, t.tm_min, t.tm_sec, (ns / 1'000'000) % 1000);
}

std::string event_text(const SoakReport& r, const SoakEvent& e) {
  std::string t = e.at_ns > 0 ? clock_text(e.at_ns) + " " + e.text : e.text;
  if (const SoakStall* s = r.host_stall_near(e.at_ns))
    t += fmt::format(" [the host itself stalled {:.1f} ms at {}]", s->late_ms, clock_text(s->at_ns));
  return t;
}

// The pose gaps over the limit, each with the time the host held the real-time core in it.
std::string pose_gap_text(const SoakReport& r) {
  double longest_core_stall = 0;
  int64_t longest_at = 0;
  for (const auto& c : r.core_stalls)
    if (c.length_ms > longest_core_stall) longest_core_stall = c.length_ms, longest_at = c.at_ns;
  std::string t = fmt::format("the real-time cores themselves: {}: held from every thread of the stack (by the host "
                              "or the kernel) {} times 0.5 ms or more{}\n",
                              r.core_witness, r.core_stalls.size(),
                              !r.core_stalls.empty() ? fmt::format(", at most {:.1f} ms (at {})", longest_core_stall,
                                                               clock_text(longest_at)) : "");
  t += fmt::format("pose gaps over {:.0f} ms (each second's longest): {}; less the time the host held the real-time "
                   "core in them, the longest is {:.1f} ms{}\n",
                   kPoseGapLimitMs, r.pose_gaps.size(), r.longest_pose_gap_of_the_stack_ms(),
                   r.longest_pose_gap_of_the_stack_ms() > kPoseGapLimitMs ? " (over the limit: the stack's own)" : "");
  for (const auto& g : r.pose_gaps)
    t += fmt::format("  {} {:.1f} ms, the host's share {:.1f} ms\n", clock_text(g.at_ns), g.gap_ms, r.host_share_ms(g));
  return t;
}

constexpr size_t kStallsListed = 20;
constexpr double kStallListedMs = 10;

}  // namespace

const SoakStall* SoakReport::host_stall_near(int64_t at_ns) const {
  if (at_ns <= 0) return nullptr;
  const SoakStall* worst = nullptr;
  for (const auto& s : host.stalls)
    if (s.at_ns >= at_ns - 1'000'000'000 && s.at_ns <= at_ns + 100'000'000 && (!worst || s.late_ms > worst->late_ms))
      worst = &s;
  return worst;
}

std::vector<std::string> SoakReport::failures() const {
  std::vector<std::string> f;
  if (shutoffs) f.push_back(fmt::format("{} shut-off{}", shutoffs, shutoffs == 1 ? "" : "s"));
  if (failsafes) f.push_back(fmt::format("{} section fail-safe{}", failsafes, failsafes == 1 ? "" : "s"));
  if (motions_refused) f.push_back(fmt::format("{} of {} goals and shapes refused", motions_refused, motions));
  if (diagnostics_failed) f.push_back(fmt::format("{} of {} diagnostics rounds failed", diagnostics_failed, diagnostics_rounds));
  for (const auto& m : memory) {
    if (m.gone) f.push_back(m.instance + " was gone at the end");
    else if (m.end_kb - m.settled_kb >= kRssGrowthLimitKb)
      f.push_back(fmt::format("{} grew {} kB after the first minute ({} -> {} kB)", m.instance, m.end_kb - m.settled_kb,
                              m.settled_kb, m.end_kb));
  }
  return f;
}

nlohmann::json SoakReport::to_json() const {
  nlohmann::json j{{"installation", installation},
                   {"minutes", minutes},
                   {"shutoffs", shutoffs},
                   {"failsafes", failsafes},
                   {"motions", motions},
                   {"motions_refused", motions_refused},
                   {"diagnostics_rounds", diagnostics_rounds},
                   {"diagnostics_failed", diagnostics_failed},
                   {"recorder_rounds_with_drops", recorder_rounds_with_drops},
                   {"longest_pose_gap_ms", longest_pose_gap_ms},
                   {"passed", failures().empty()},
                   {"failures", failures()}};
  for (const auto& l : loops)
    j["loops"].push_back({{"instance", l.instance}, {"loop", l.loop}, {"cycles", l.cycles}, {"overruns", l.overruns},
                          {"lateness_p50_us", l.lateness_p50_us}, {"lateness_p99_us", l.lateness_p99_us},
                          {"lateness_max_us", l.lateness_max_us}, {"longest_input_gap_ms", l.longest_input_gap_ms},
                          {"lateness_max_at_ns", l.lateness_max_at_ns}, {"longest_input_gap_at_ns", l.longest_input_gap_at_ns}});
  j["events"] = nlohmann::json::array();
  for (const auto& e : events) {
    nlohmann::json je{{"at_ns", e.at_ns}, {"text", e.text}};
    if (const SoakStall* s = host_stall_near(e.at_ns)) je["host_stall"] = {{"at_ns", s->at_ns}, {"late_ms", s->late_ms}};
    j["events"].push_back(je);
  }
  j["host"] = {{"witness", host.witness}, {"wakeups", host.wakeups}, {"max_late_ms", host.max_late_ms},
               {"max_late_at_ns", host.max_late_at_ns}, {"late_over_5ms", host.late_over_5ms},
               {"stalls", nlohmann::json::array()}};
  for (const auto& s : host.stalls) j["host"]["stalls"].push_back({{"at_ns", s.at_ns}, {"late_ms", s.late_ms}});
  j["pose_gaps"] = nlohmann::json::array();
  for (const auto& g : pose_gaps)
    j["pose_gaps"].push_back({{"at_ns", g.at_ns}, {"gap_ms", g.gap_ms}, {"host_share_ms", host_share_ms(g)}});
  j["longest_pose_gap_of_the_stack_ms"] = longest_pose_gap_of_the_stack_ms();
  j["core_witness"] = core_witness;
  j["core_stall_count"] = core_stalls.size();
  j["core_stalls"] = nlohmann::json::array();
  for (const auto& c : core_stalls)
    j["core_stalls"].push_back({{"cpu", c.cpu}, {"at_ns", c.at_ns}, {"length_ms", c.length_ms}});
  for (const auto& m : memory)
    j["memory"].push_back({{"instance", m.instance}, {"levitating_kb", m.levitating_kb}, {"settled_kb", m.settled_kb},
                           {"end_kb", m.end_kb}, {"gone", m.gone}, {"cpu_percent", m.cpu_percent},
                           {"realtime_cpu_percent", m.realtime_cpu_percent}});
  return j;
}
double SoakReport::host_share_ms(const SoakPoseGap& g) const {
  const int64_t gap_start = g.at_ns - static_cast<int64_t>(g.gap_ms * 1e6) - 1'000'000, gap_end = g.at_ns + 1'000'000;
  // The stalls clipped to the gap, as a union: two loops' cores held at the same instant are one hold, not two.
  std::vector<std::pair<int64_t, int64_t>> held;
  for (const auto& c : core_stalls) {
    const int64_t start = std::max(gap_start, c.at_ns - static_cast<int64_t>(c.length_ms * 1e6));
    const int64_t end = std::min(gap_end, c.at_ns);
    if (end > start) held.emplace_back(start, end);
  }
  std::sort(held.begin(), held.end());
  int64_t total = 0, covered_to = gap_start;
  for (const auto& [start, end] : held) {
    total += std::max<int64_t>(0, end - std::max(start, covered_to));
    covered_to = std::max(covered_to, end);
  }
  return std::min(g.gap_ms, static_cast<double>(total) * 1e-6);
}

double SoakReport::longest_pose_gap_of_the_stack_ms() const {
  double longest = 0;
  for (const auto& g : pose_gaps) longest = std::max(longest, g.gap_ms - host_share_ms(g));
  return longest;
}

std::string SoakReport::to_text() const {
  std::string t = fmt::format("soak of {}: {:.1f} min, {} shut-offs, {} section fail-safes, {} goals and shapes ({} "
                              "refused), {} diagnostics rounds ({} failed, {} with the recorder missing samples), "
                              "longest pose gap {:.1f} ms\n",
                              installation, minutes, shutoffs, failsafes, motions, motions_refused, diagnostics_rounds,
                              diagnostics_failed, recorder_rounds_with_drops, longest_pose_gap_ms);
  t += "loop lateness (how late each cycle started), since each service started:\n";
  t += fmt::format("  {:<16} {:<10} {:>10} {:>9} {:>8} {:>8} {:>10} {:>12} {:>9} {:>12}\n", "service", "loop", "cycles",
                   "overruns", "p50 us", "p99 us", "max us", "max at", "gap ms", "gap at");
  for (const auto& l : loops)
    t += fmt::format("  {:<16} {:<10} {:>10} {:>9} {:>8.0f} {:>8.0f} {:>10.0f} {:>12} {:>9.1f} {:>12}\n", l.instance,
                     l.loop, l.cycles, l.overruns, l.lateness_p50_us, l.lateness_p99_us, l.lateness_max_us,
                     clock_text(l.lateness_max_at_ns), l.longest_input_gap_ms, clock_text(l.longest_input_gap_at_ns));
  if (host.wakeups > 0)
    t += fmt::format("the host itself: a witness thread ({}) woke at most {:.1f} ms late (at {}), {} "
                     "times 5 ms or more in {} wake-ups; a loop stall at that instant is the host's, not the stack's\n",
                     host.witness, host.max_late_ms, clock_text(host.max_late_at_ns), host.late_over_5ms, host.wakeups);
  std::vector<SoakStall> longest;
  for (const auto& s : host.stalls)
    if (s.late_ms >= kStallListedMs) longest.push_back(s);
  std::sort(longest.begin(), longest.end(), [](const auto& a, const auto& b) { return a.late_ms > b.late_ms; });
  if (longest.size() > kStallsListed) longest.resize(kStallsListed);
  std::sort(longest.begin(), longest.end(), [](const auto& a, const auto& b) { return a.at_ns < b.at_ns; });
  if (!longest.empty()) {
    t += fmt::format("  its stalls of {:.0f} ms or more{}:", kStallListedMs, longest.size() == kStallsListed ? " (the longest)" : "");
    for (const auto& s : longest) t += fmt::format(" {} {:.1f} ms,", clock_text(s.at_ns), s.late_ms);
    t.back() = '\n';
  }
  t += pose_gap_text(*this);
  t += "resident memory, kB (levitating / after the first minute / end), and CPU (% of one core, real-time part):\n";
  double cpu = 0, realtime = 0;
  for (const auto& m : memory) {
    t += fmt::format("  {:<16} {:>8} {:>8} {:>8}{}   cpu {:5.1f} %  rt {:5.1f} %\n", m.instance, m.levitating_kb,
                     m.settled_kb, m.end_kb, m.gone ? "  (gone)" : fmt::format("  {:+6} kB", m.end_kb - m.settled_kb),
                     m.cpu_percent, m.realtime_cpu_percent);
    cpu += m.cpu_percent;
    realtime += m.realtime_cpu_percent;
  }
  if (!memory.empty()) t += fmt::format("  {:<16} {:>36}   cpu {:5.1f} %  rt {:5.1f} %\n", "all", "", cpu, realtime);
  for (const auto& e : events) t += "  event: " + event_text(*this, e) + "\n";
  const auto f = failures();
  if (f.empty()) t += "PASSED\n";
  for (const auto& line : f) t += "FAILED: " + line + "\n";
  return t;
}

}  // namespace mf::diagnostics
