#include "common/service/fastdds_log.hpp"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>

#include <fastdds/dds/log/Log.hpp>
#include <spdlog/spdlog.h>

namespace mf::service {
namespace {

// Messages Fast DDS 2.9 logs in ordinary operation, not worth an operator's attention: the shared-memory
// buffer notice on normal traffic (upstream issue 6206), a reader unmatching a deleted writer at shutdown, and
// the SQL content filter's cleanup complaint when type objects are registered, and data that reaches a
// participant while its reader is still being created, and the type lookup service registering a type it has
// already registered (seen in the spy when more than one peer answers for a type it was not built with; a
// registration that really conflicts fails the spy's own TopicTap with a reason). And another vendor's farewell:
// a participant or endpoint of Cyclone DDS 0.10 that leaves says so with a dispose that carries its key serialized
// (28 bytes, a parameter list) and no key hash; Fast DDS 2.9 cannot read it, logs the last three lines for each one
// at every service, and drops the peer when its lease ends, which PeerLog says with the vendor (issue 25).
constexpr const char* kBenign[] = {"segment_size may be insufficient", "Automatically unmatching on ~WriterProxy",
                                   "Error deleting DynamicData", "Data received when NO readers are listening",
                                   "Another type with the same name", "too large key-only data",
                                   "Received change with no Key", "Problem getting the key of the change"};

// Said once per datagram while a peer does not answer ARP (its datagrams fill the socket's send buffer; the UDP
// transports send without blocking: deploy/qos/magfloor_qos.xml): counted, and said at most once a second.
constexpr const char* kSendDropped = "UDP send would have blocked";
constexpr const char* kReceiveFailed = "Error receiving data";
// DDS Security: a message to a peer whose keys have not arrived yet is not sent. Said once per message in the
// second of each handshake (about 5000 lines from the prototype's seven services as they start): counted.
constexpr const char* kKeysPending = "No key material yet";

// A message Fast DDS logs once per occurrence, counted instead, its line said at most once per `period`.
class CountedLine {
 public:
  explicit CountedLine(std::chrono::seconds period) : period_(period) {}
  // One more. When `period` has passed since the last line: say(how many since it, this one included; whether this
  // is the first line).
  template <class Say>
  void add(const Say& say) {
    ++count_;
    const auto now = std::chrono::steady_clock::now();
    if (now - said_ < period_) return;
    say(count_, said_ == std::chrono::steady_clock::time_point{});
    count_ = 0;
    said_ = now;
  }

 private:
  std::chrono::seconds period_;
  uint64_t count_ = 0;
  std::chrono::steady_clock::time_point said_{};
};

std::atomic<mf::dds::EventSink*> g_security_events{nullptr};

class SpdlogConsumer : public eprosima::fastdds::dds::LogConsumer {
 public:
  void Consume(const eprosima::fastdds::dds::Log::Entry& entry) override {
    using eprosima::fastdds::dds::Log;
    for (const char* benign : kBenign)
      if (entry.message.find(benign) != std::string::npos) return;
    if (entry.message.find(kSendDropped) != std::string::npos) return count_dropped_send();
    if (entry.message.find(kReceiveFailed) != std::string::npos) return count_receive_error(entry.message);
    if (entry.message.find(kKeysPending) != std::string::npos) return count_keys_pending();
    const auto level = entry.kind == Log::Kind::Error ? spdlog::level::err
                       : entry.kind == Log::Kind::Warning ? spdlog::level::warn
                                                          : spdlog::level::debug;
    const std::string category = entry.context.category ? entry.context.category : "";
    spdlog::log(level, "fastdds [{}] {}", category, entry.message);
    if (entry.kind == Log::Kind::Error && category.rfind("SECURITY", 0) == 0) report_security_error(entry.message);
  }

 private:
  void report_security_error(const std::string& message) {
    mf::dds::EventSink* events = g_security_events.load();
    if (!events) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - security_window_ >= std::chrono::seconds(10)) security_window_ = now, security_reported_ = 0;
    if (++security_reported_ > 10) return;
    events->post({mf::dds::EventSeverity::kError, mf::dds::EventKind::kSecurity, "", "DDS Security: " + message, 1,
                  -1, -1, 0});
  }
  std::chrono::steady_clock::time_point security_window_{};
  int security_reported_ = 0;

  void count_dropped_send() {  // on Fast DDS's one logging thread
    dropped_.add([](uint64_t n, bool) {
      spdlog::warn("fastdds: {} UDP datagram(s) dropped since the last such line: the socket's send buffer was full "
                   "(a peer that does not answer, its datagrams waiting for ARP?)", n);
    });
  }
  // The shared-memory listener's complaint, said once per 10 s with a count: a listener that spins on a message it
  // cannot read (common/realtime/spin_watch.hpp) logs it at every turn, hundreds of thousands of lines.
  void count_receive_error(const std::string& message) {
    receive_errors_.add([&](uint64_t n, bool) {
      if (n > 1) spdlog::warn("fastdds: {} more shared-memory receive errors since the last such line", n - 1);
      spdlog::warn("fastdds: {}", message);
    });
  }
  void count_keys_pending() {
    keys_pending_.add([](uint64_t n, bool first) {
      spdlog::info("fastdds: {} message(s) to a peer whose DDS Security keys had not arrived yet held back{}", n,
                   first ? " (its handshake under way; counted, and said every 10 s at most while it lasts)"
                         : " since the last such line");
    });
  }
  CountedLine dropped_{std::chrono::seconds(1)};
  CountedLine receive_errors_{std::chrono::seconds(10)};
  CountedLine keys_pending_{std::chrono::seconds(10)};
};

}  // namespace

void route_fastdds_log_to_spdlog(bool warnings) {
  using eprosima::fastdds::dds::Log;
  Log::ClearConsumers();
  Log::RegisterConsumer(std::make_unique<SpdlogConsumer>());
  Log::SetVerbosity(warnings ? Log::Kind::Warning : Log::Kind::Error);
}

void report_security_errors_to(mf::dds::EventSink* events) { g_security_events.store(events); }

void quiet_fastdds_warnings() {
  using eprosima::fastdds::dds::Log;
  Log::SetVerbosity(Log::Kind::Error);
}

}  // namespace mf::service
