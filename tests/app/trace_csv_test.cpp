// The trace is written beside its name and put in place only when complete: an interrupted or
// failed run never leaves a CSV cut mid-row under the trace's name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "gazesim/trace_csv.hpp"

namespace mesen::app {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path path = fs::path(::testing::TempDir()) / name;
  fs::remove(path);
  fs::remove(path.string() + ".partial");
  return path;
}

size_t lines_of(const fs::path& path) {
  std::ifstream in(path);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

TEST(TraceCsv, ThePartialFileBecomesTheTraceOnlyWhenClosed) {
  const fs::path path = fresh("trace_closed.csv");
  TraceCsv trace(path.string(), "paper");
  FrameRecord frame;
  for (int i = 0; i < 3; ++i) {
    frame.t_s = i / 90.0;
    trace.add(frame);
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::exists(path.string() + ".partial"));
  trace.close();
  EXPECT_TRUE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));
  EXPECT_EQ(lines_of(path), 4u);  // the header and three rows
}

TEST(TraceCsv, ATraceNeverClosedLeavesNothingBehind) {
  const fs::path path = fresh("trace_abandoned.csv");
  {
    TraceCsv trace(path.string(), "paper");
    trace.add(FrameRecord{});
  }  // the run stopped (an exception) before close()
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));
}

TEST(TraceCsv, AnEarlierTraceIsKeptUntilTheNewOneIsComplete) {
  const fs::path path = fresh("trace_kept.csv");
  std::ofstream(path) << "the earlier run's trace\n";
  {
    TraceCsv trace(path.string(), "paper");
    trace.add(FrameRecord{});
  }
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "the earlier run's trace");
}

}  // namespace
}  // namespace mesen::app
