#include <gtest/gtest.h>

#include <fstream>

#include "common/diagnostics/csv_log.hpp"
#include "common/diagnostics/topic_pattern.hpp"

namespace mf::diagnostics {
namespace {

std::vector<std::string> lines(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(CsvLog, WritesHeaderAndRoundTripsValues) {
  const auto dir = std::filesystem::temp_directory_path() / "mf_csv_log_test";
  std::filesystem::remove_all(dir);
  const double x = 0.1 + 0.2;
  {
    CsvLog log(dir, 0);
    log.write("mf/pose", {10, 20, "01.0f", 1}, {{"p[0]", x}, {"p[1]", 1.0f / 3.0f}, {"text", std::string("a,\"b\"")}});
    EXPECT_EQ(log.rows("mf/pose"), 1u);
  }
  const auto l = lines(dir / "mf_pose.csv");
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0], "source_timestamp_ns,reception_timestamp_ns,writer_guid,sequence,p[0],p[1],text");
  const auto cells = split_csv_line(l[1]);
  ASSERT_EQ(cells.size(), 7u);
  EXPECT_EQ(std::stod(cells[4]), x);
  EXPECT_EQ(std::stof(cells[5]), 1.0f / 3.0f);
  EXPECT_EQ(cells[6], "a,\"b\"");
}

TEST(CsvLog, RotatesBySizeWithAHeaderInEveryFile) {
  const auto dir = std::filesystem::temp_directory_path() / "mf_csv_log_rotate";
  std::filesystem::remove_all(dir);
  CsvLog log(dir, 200);
  for (uint64_t i = 0; i < 40; ++i) log.write("mf/x", {0, 0, "w", i}, {{"v", static_cast<double>(i)}});
  log.flush();
  const auto files = log.files();
  ASSERT_GT(files.size(), 2u);
  size_t rows = 0;
  for (const auto& f : files) {
    const auto l = lines(f);
    EXPECT_EQ(l.at(0).rfind("source_timestamp_ns", 0), 0u) << f;
    rows += l.size() - 1;
  }
  EXPECT_EQ(rows, 40u);
  EXPECT_EQ(files[1].filename(), "mf_x.1.csv");
}

TEST(CsvLog, UnwritableDirectoryIsAClearError) {
  EXPECT_THROW(CsvLog("/proc/no/such/dir", 0), std::runtime_error);
}

TEST(TopicPattern, CommaSeparatedGlobs) {
  const TopicPattern p("mf/pose, mf/controller/*");
  EXPECT_TRUE(p.matches("mf/pose"));
  EXPECT_TRUE(p.matches("mf/controller/status"));
  EXPECT_FALSE(p.matches("mf/pose2"));
  EXPECT_TRUE(TopicPattern("mf/*").matches("mf/sensor/camera"));
  EXPECT_TRUE(TopicPattern("").matches("anything"));
}

}  // namespace
}  // namespace mf::diagnostics
