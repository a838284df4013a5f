#include <gtest/gtest.h>

#include "common/diagnostics/content_filter.hpp"

namespace mf::diagnostics {
namespace {

const Fields kSample{{"mover_id", uint64_t{0}},
                     {"position_m[2]", 0.006},
                     {"valid", true},
                     {"source", std::string("amplifier/3")}};

TEST(ContentFilter, ComparesNumbersTextAndTruth) {
  EXPECT_TRUE(ContentFilter("position_m[2] > 0.005").matches(kSample));
  EXPECT_FALSE(ContentFilter("position_m[2] <= 0.005").matches(kSample));
  EXPECT_TRUE(ContentFilter("source = 'amplifier/3'").matches(kSample));
  EXPECT_FALSE(ContentFilter("source <> \"amplifier/3\"").matches(kSample));
  EXPECT_TRUE(ContentFilter("valid").matches(kSample));
  EXPECT_TRUE(ContentFilter("valid == true").matches(kSample));
}

TEST(ContentFilter, CombinesWithPrecedenceAndParentheses) {
  EXPECT_TRUE(ContentFilter("mover_id = 1 or mover_id = 0 and valid").matches(kSample));
  EXPECT_FALSE(ContentFilter("(mover_id = 1 or mover_id = 0) and not valid").matches(kSample));
  EXPECT_TRUE(ContentFilter("NOT mover_id = 1 AND position_m[2] > 0").matches(kSample));
}

TEST(ContentFilter, EmptyMatchesEverything) {
  EXPECT_TRUE(ContentFilter().matches(kSample));
  EXPECT_TRUE(ContentFilter("  ").empty());
}

TEST(ContentFilter, SyntaxErrorsNameThePosition) {
  try {
    ContentFilter("mover_id = ");
    FAIL() << "no error";
  } catch (const FilterError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a value after '='"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ContentFilter("(valid"), FilterError);
  EXPECT_THROW(ContentFilter("valid and"), FilterError);
  EXPECT_THROW(ContentFilter("source = 'open"), FilterError);
}

TEST(ContentFilter, ReportsFieldsTheSampleLacks) {
  const ContentFilter f("posx > 1 or valid or posx < 0");
  EXPECT_FALSE(ContentFilter("posx > 1").matches(kSample));
  EXPECT_EQ(f.unknown_fields(kSample), std::vector<std::string>{"posx"});
}

}  // namespace
}  // namespace mf::diagnostics
