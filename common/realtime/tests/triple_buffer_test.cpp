#include <gtest/gtest.h>

#include <array>
#include <thread>

#include "common/realtime/triple_buffer.hpp"

namespace mf::realtime {
namespace {

struct Sample {
  uint64_t seq = 0;
  std::array<uint64_t, 32> copies{};  // all equal to seq in a whole value
};

TEST(TripleBuffer, ReaderSeesOnlyWholeNewValuesInOrder) {
  TripleBuffer<Sample> buffer;
  Sample s;
  EXPECT_FALSE(buffer.take(s));
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (uint64_t i = 1; i <= 200000; ++i) {
      Sample& w = buffer.write_slot();
      w.seq = i;
      w.copies.fill(i);
      buffer.publish();
    }
    done = true;
  });
  uint64_t last = 0, taken = 0;
  while (true) {
    const bool finished = done.load();
    if (!buffer.take(s)) {
      if (finished) break;  // the writer is done and its last value was taken
      continue;
    }
    for (uint64_t c : s.copies) ASSERT_EQ(c, s.seq);  // never torn
    ASSERT_GT(s.seq, last);                            // never old, never twice
    last = s.seq;
    ++taken;
  }
  writer.join();
  EXPECT_GT(taken, 0u);
  EXPECT_EQ(last, 200000u);
}

}  // namespace
}  // namespace mf::realtime
