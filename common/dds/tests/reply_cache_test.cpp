// A repeated command (same sender, same request id) gets the first answer back; anything else is new.
#include <gtest/gtest.h>

#include "common/dds/reply_cache.hpp"

namespace {

TEST(ReplyCache, ARepeatFindsTheFirstAnswerAndNothingElseDoes) {
  mf::dds::ReplyCache cache(4);
  EXPECT_FALSE(cache.find("ctl-1", 7));
  cache.remember("ctl-1", 7, {true, "levitating"});
  const auto again = cache.find("ctl-1", 7);
  ASSERT_TRUE(again);
  EXPECT_TRUE(again->accepted);
  EXPECT_EQ(again->message, "levitating");
  EXPECT_FALSE(cache.find("ctl-2", 7)) << "another client's command with the same number is a new command";
  EXPECT_FALSE(cache.find("ctl-1", 8));
}

TEST(ReplyCache, ForgetsTheOldestPastItsCapacity) {
  mf::dds::ReplyCache cache(2);
  cache.remember("a", 1, {false, "one"});
  cache.remember("a", 2, {false, "two"});
  cache.remember("a", 3, {false, "three"});
  EXPECT_FALSE(cache.find("a", 1));
  ASSERT_TRUE(cache.find("a", 2));
  ASSERT_TRUE(cache.find("a", 3));
  EXPECT_EQ(cache.find("a", 3)->message, "three");
}

}  // namespace
