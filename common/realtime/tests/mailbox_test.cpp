#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "common/realtime/mailbox.hpp"

namespace mf::realtime {
namespace {

using namespace std::chrono_literals;

struct Request {
  int asker = 0;
  int number = 0;
};

// Four command threads and a sequencer ask at once while a 1 kHz loop polls: every request is carried out once,
// and every asker gets its own verdict back.
TEST(Mailbox, ConcurrentAskersEachGetTheirOwnVerdictAndNoneIsLost) {
  Mailbox<Request, std::string> mailbox;
  std::atomic<bool> stop{false};
  std::vector<int> applied(5, 0);
  std::thread loop([&] {
    while (!stop) {
      mailbox.poll([&](Request& r) {
        ++applied[r.asker];
        return std::to_string(r.asker) + ":" + std::to_string(r.number);
      });
      std::this_thread::sleep_for(1ms);
    }
  });
  constexpr int kEach = 40;
  std::vector<int> right(5, 0), missed(5, 0);
  std::vector<std::thread> askers;
  for (int a = 0; a < 5; ++a)
    askers.emplace_back([&, a] {
      for (int n = 0; n < kEach; ++n) {
        Request r{a, n};
        const auto verdict = mailbox.ask(r, 5s);
        if (!verdict) ++missed[a];
        else if (*verdict == std::to_string(a) + ":" + std::to_string(n)) ++right[a];
      }
    });
  for (auto& t : askers) t.join();
  stop = true;
  loop.join();
  for (int a = 0; a < 5; ++a) {
    EXPECT_EQ(missed[a], 0) << "asker " << a;
    EXPECT_EQ(right[a], kEach) << "asker " << a;
    EXPECT_EQ(applied[a], kEach) << "asker " << a;
  }
}

TEST(Mailbox, ARequestNotTakenInTimeIsWithdrawnAndNeverCarriedOutLater) {
  Mailbox<Request, std::string> mailbox;
  Request r{1, 7};
  EXPECT_FALSE(mailbox.ask(r, 20ms).has_value());
  int applied = 0;
  EXPECT_FALSE(mailbox.poll([&](Request&) {
    ++applied;
    return std::string("late");
  }));
  EXPECT_EQ(applied, 0);
}

TEST(Mailbox, PollNeverWaitsForAnAskerHoldingTheSlot) {
  Mailbox<Request, int> mailbox;
  std::atomic<bool> asked{false};
  std::thread asker([&] {
    Request r{0, 1};
    asked = true;
    EXPECT_EQ(mailbox.ask(r, 2s), 42);
  });
  while (!asked) std::this_thread::yield();
  const auto start = std::chrono::steady_clock::now();
  bool done = false;
  int polls = 0;
  while (!done && polls < 100000) {
    done = mailbox.poll([](Request& r) { return 41 + r.number; });
    ++polls;
  }
  EXPECT_TRUE(done);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 1s);
  asker.join();
}

}  // namespace
}  // namespace mf::realtime
