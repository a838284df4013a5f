// The stale shared-memory cleaner (common/launch/stale_shm.hpp) against Fast DDS making participants at the same
// time, as when a test makes its participant while the launcher it started cleans: no live participant's segment
// may go. A participant that lost its segment is one whose peers cannot read it (their listeners spin on its first
// message in Fast DDS 2.9: transport_spin_test).
#include <gtest/gtest.h>
#include <dirent.h>

#include <atomic>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

#include "common/launch/stale_shm.hpp"
#include "tests/support/process.hpp"

namespace mf::testing {
namespace {

// Fast DDS's segments in /dev/shm: fastrtps_<16 hex digits>, without the lock files and ports.
std::set<std::string> segments() {
  std::set<std::string> names;
  if (DIR* d = opendir("/dev/shm")) {
    while (dirent* e = readdir(d)) {
      const std::string name = e->d_name;
      if (name.rfind("fastrtps_", 0) == 0 && name.rfind("fastrtps_port", 0) != 0 && name.find('_', 9) == std::string::npos)
        names.insert(name);
    }
    closedir(d);
  }
  return names;
}

TEST(StaleSharedMemoryCleaner, NeverRemovesTheSegmentOfAParticipantBeingMade) {
  std::atomic<bool> stop{false};
  std::atomic<int> passes{0};
  std::vector<std::thread> cleaners;  // a few at once, as several launchers and tests would
  for (int k = 0; k < 3; ++k)
    cleaners.emplace_back([&] {
      while (!stop) {
        mf::launch::clean_stale_shared_memory();
        ++passes;
      }
    });
  // Fast DDS's own participant on shared memory alone (ours number their ports for four per process).
  namespace fdds = eprosima::fastdds::dds;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  int made = 0, lost = 0;
  for (; made < 300; ++made) {
    const auto before = segments();
    auto* participant = factory->create_participant(test_domain_id(), qos);
    ASSERT_NE(participant, nullptr);
    int fresh = 0;
    for (const auto& name : segments()) fresh += before.count(name) == 0;
    if (fresh == 0) ++lost;
    factory->delete_participant(participant);
  }
  stop = true;
  for (auto& c : cleaners) c.join();
  EXPECT_GT(passes.load(), made) << "the cleaner ran beside every participant made";
  EXPECT_EQ(lost, 0) << lost << " of " << made << " participants lost their segment to the cleaner";
}

}  // namespace
}  // namespace mf::testing
