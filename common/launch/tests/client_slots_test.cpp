#include "common/launch/client_slots.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/launch/shm_ports.hpp"

namespace mf::launch {
namespace {

class ClientSlots : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("mf_slots_" + std::to_string(getpid()));
    shm_ = dir_ / "shm";
    std::filesystem::create_directories(shm_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_, shm_;
};

TEST_F(ClientSlots, ATakenSlotIsNotGivenTwiceAndACleanOneIsGivenAgain) {
  auto first = ClientSlot::take(7, dir_);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->slot(), 0);
  auto second = ClientSlot::take(7, dir_);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->slot(), 1);
  EXPECT_EQ(second->port_block(), first->port_block() + 4);
  EXPECT_FALSE(shm_port_owner(first->port_block() + kUserPort)) << "a slot's port is read as a process's";
  first->release_clean();
  auto third = ClientSlot::take(7, dir_);
  ASSERT_TRUE(third);
  EXPECT_EQ(third->slot(), 0);  // the same ports as the tool before: the services map nothing new
  // Another domain has slots of its own, on other ports.
  auto other = ClientSlot::take(8, dir_);
  ASSERT_TRUE(other);
  EXPECT_EQ(other->slot(), 0);
  EXPECT_NE(other->port_block(), third->port_block());
}

TEST_F(ClientSlots, AKilledToolsSlotIsSkippedUntilTheLauncherFreesIt) {
  const pid_t child = fork();
  if (child == 0) {
    auto s = ClientSlot::take(3, dir_);
    _exit(s && s->slot() == 0 ? 0 : 1);  // dies holding it, never released clean
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  auto next = ClientSlot::take(3, dir_);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->slot(), 1) << "a slot whose ports the services hold dead was given out";
  const std::string port = "fastrtps_port" + std::to_string(ClientSlot::port_block(3, 0) + kUserPort);
  const std::string neighbour = "fastrtps_port" + std::to_string(ClientSlot::port_block(3, 1) + kUserPort);
  for (const std::string& f : {port, port + "_el", "sem." + port + "_mutex", neighbour})
    std::ofstream(shm_ / f) << "x";
  EXPECT_EQ(reset_abandoned_client_slots(3, dir_, shm_), 1);  // slot 1 is held by `next`: left alone
  EXPECT_FALSE(std::filesystem::exists(shm_ / port));
  EXPECT_FALSE(std::filesystem::exists(shm_ / (port + "_el")));
  EXPECT_FALSE(std::filesystem::exists(shm_ / ("sem." + port + "_mutex")));
  EXPECT_TRUE(std::filesystem::exists(shm_ / neighbour));
  auto again = ClientSlot::take(3, dir_);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->slot(), 0);
}

TEST_F(ClientSlots, WhenEverySlotIsTakenThereIsNone) {
  std::vector<ClientSlot> held;
  for (int i = 0; i < kClientSlotsPerDomain; ++i) {
    auto s = ClientSlot::take(5, dir_);
    ASSERT_TRUE(s);
    held.push_back(std::move(*s));
  }
  EXPECT_FALSE(ClientSlot::take(5, dir_));
}

}  // namespace
}  // namespace mf::launch
