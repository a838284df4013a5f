// A service whose shared-memory listener spins (Fast DDS 2.9: a message whose sender left before it was read;
// common/realtime/spin_watch.hpp) says so and puts that thread aside, and the host's other transport threads run
// again: the service still answers. Made to happen on purpose: the service is stopped (SIGSTOP) while a peer on
// shared memory alone announces itself straight to the service's discovery port and leaves, so that the peer's
// first message waits in that port and its segment is gone when the service reads it.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <thread>

#include "common/launch/shm_ports.hpp"
#include "tests/support/ctl.hpp"
#include "tests/support/process.hpp"

namespace mf::testing {
namespace {

using namespace std::chrono_literals;

TEST(TransportSpin, AServiceWhoseListenerSpinsSaysSoPutsItAsideAndStillAnswers) {
  const std::string domain = std::to_string(test_domain_id());
  Process supervisor({bin_path("magfloor-supervisor"), "--installation", "prototype64-camera", "--domain", domain});
  ASSERT_TRUE(supervisor.wait_for_output("threads:", 20s)) << supervisor.output();
  ASSERT_EQ(run_ctl({"ping"}, 5, 30s).exit_code, 0) << supervisor.output();

  ASSERT_EQ(kill(supervisor.pid(), SIGSTOP), 0);
  {
    const uint32_t port = mf::launch::shm_port_block(supervisor.pid(), 0) + mf::launch::kMetatrafficPort;
    Process peer({test_bin_path("mf-dds-peer"), "announce-shm", domain, std::to_string(port)});
    ASSERT_NE(peer.wait(20s), -1) << peer.output();
    ASSERT_NE(peer.output().find("and left"), std::string::npos) << peer.output();
  }
  ASSERT_EQ(kill(supervisor.pid(), SIGCONT), 0);

  ASSERT_TRUE(supervisor.wait_for_output("spun on its CPU", 20s))
      << "the peer's message did not make the listener spin, or the spin was not found:\n" << supervisor.output();
  EXPECT_TRUE(supervisor.wait_for_output("It now runs SCHED_IDLE", 1s)) << supervisor.output();
  const auto ping = run_ctl({"ping"}, 5, 30s);
  EXPECT_EQ(ping.exit_code, 0) << "the service no longer answers:\n" << ping.output << supervisor.output();
  supervisor.signal(SIGTERM);
  EXPECT_NE(supervisor.wait(20s), -1) << supervisor.output();
  clean_dds_shared_memory();
}

}  // namespace
}  // namespace mf::testing
