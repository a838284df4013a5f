// A service whose shared-memory listener spins (Fast DDS 2.9: a message whose sender left before it was read;
// common/realtime/spin_watch.hpp) says so and puts that thread aside, and the host's other transport threads run
// again: the service still answers. Made to happen on purpose: the service is stopped (SIGSTOP) while a peer on
// shared memory alone announces itself straight to the service's discovery port and leaves, so that the peer's
// first message waits in that port and its segment is gone when the service reads it.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "common/launch/shm_ports.hpp"
#include "tests/support/ctl.hpp"
#include "tests/support/process.hpp"

namespace mf::testing {
namespace {

using namespace std::chrono_literals;

// The scene is set only if Fast DDS's own health check has not already condemned the stopped service's port: the
// peer, opening that port, waits up to healthy_check_timeout_ms (1 s) for every waiting listener's counter to move
// since the port was last verified, and a listener stopped after the verification but before its next timed wake
// (every third of that timeout) never moves it; the port is then marked not ok and, once the service runs again,
// removed, and no message waits in it. The ping makes a verification: the service, finding the client, opens its
// port, and that wakes the service's watchdog, which verifies its own ports when a second has passed since the last
// look. Stopped at once after the ping, the service was stopped in that third of a second 8 times in 10 (read from
// the port's listener status in shared memory); half a second later, after the listener's next timed wake and
// before the watchdog's next look, 0 in 10. The outcome is still told apart by what the service logs, and the
// scene set again with a new service.
constexpr auto kAfterTheListenersNextWake = 500ms;
// What the service logs, by outcome: the scene was set (its listener spun), or Fast DDS condemned the port first.
constexpr int kSpun = 0, kPortCondemned = 1;
const std::vector<std::string> kOutcomeLines{"spun on its CPU", "port marked as not ok"};

TEST(TransportSpin, AServiceWhoseListenerSpinsSaysSoPutsItAsideAndStillAnswers) {
  const std::string domain = std::to_string(test_domain_id());
  constexpr int kAttempts = 4;
  for (int attempt = 1; attempt <= kAttempts; ++attempt) {
    Process supervisor({bin_path("magfloor-supervisor"), "--installation", "prototype64-camera", "--domain", domain});
    ASSERT_TRUE(supervisor.wait_for_output("threads:", 20s)) << supervisor.output();
    ASSERT_EQ(run_ctl({"ping"}, 5, 30s).exit_code, 0) << supervisor.output();
    std::this_thread::sleep_for(kAfterTheListenersNextWake);

    ASSERT_EQ(kill(supervisor.pid(), SIGSTOP), 0);
    {
      const uint32_t port = mf::launch::shm_port_block(supervisor.pid(), 0) + mf::launch::kMetatrafficPort;
      Process peer({test_bin_path("mf-dds-peer"), "announce-shm", domain, std::to_string(port)});
      ASSERT_NE(peer.wait(20s), -1) << peer.output();
      ASSERT_NE(peer.output().find("and left"), std::string::npos) << peer.output();
    }
    ASSERT_EQ(kill(supervisor.pid(), SIGCONT), 0);

    const int seen = supervisor.wait_for_any_output(kOutcomeLines, 20s);
    if (seen == kPortCondemned && attempt < kAttempts) {
      std::printf("attempt %d: Fast DDS's health check condemned the stopped service's port first; again\n", attempt);
      supervisor.signal(SIGTERM);
      EXPECT_NE(supervisor.wait(20s), -1) << supervisor.output();
      clean_dds_shared_memory();
      continue;
    }
    ASSERT_EQ(seen, kSpun) << "the peer's message did not make the listener spin, or the spin was not found"
                           << " (attempt " << attempt << "):\n" << supervisor.output();
    EXPECT_TRUE(supervisor.wait_for_output("It now runs SCHED_IDLE", 1s)) << supervisor.output();
    const auto ping = run_ctl({"ping"}, 5, 30s);
    EXPECT_EQ(ping.exit_code, 0) << "the service no longer answers:\n" << ping.output << supervisor.output();
    supervisor.signal(SIGTERM);
    EXPECT_NE(supervisor.wait(20s), -1) << supervisor.output();
    clean_dds_shared_memory();
    return;
  }
}

}  // namespace
}  // namespace mf::testing
