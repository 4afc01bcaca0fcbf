// The progress line: plain lines at each tenth only for work past two seconds, a terminal's line
// redrawn in place at most four times a second, and nothing at all when quiet.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "cli/progress.hpp"

namespace mesen::app::cli {
namespace {

// A FILE* whose text the test reads back.
struct Captured {
  std::FILE* file = std::tmpfile();
  ~Captured() { std::fclose(file); }
  std::string text() const {
    std::fflush(file);
    std::string out;
    std::rewind(file);
    for (int c; (c = std::fgetc(file)) != EOF;) out += static_cast<char>(c);
    return out;
  }
};

TEST(Progress, PlainOutputSaysNothingForShortWork) {
  Captured out;
  double now = 0.0;
  Progress p("work", out.file, false, [&] { return now; });
  for (int i = 1; i <= 10; ++i) {
    now = 0.15 * i;  // 1.5 s in all
    p.update(i / 10.0);
  }
  p.finish();
  EXPECT_EQ(out.text(), "");
}

TEST(Progress, PlainOutputSaysEachTenthOnceAfterTwoSeconds) {
  Captured out;
  double now = 0.0;
  Progress p("gaze-sim", out.file, false, [&] { return now; });
  for (int i = 1; i <= 100; ++i) {
    now = 0.1 * i;  // 10 s in all: nothing before two seconds
    p.update(i / 100.0);
  }
  p.finish();
  const std::string text = out.text();
  EXPECT_EQ(text.find("gaze-sim: 10%"), std::string::npos) << text;
  EXPECT_NE(text.find("gaze-sim: 30% · 0:03 elapsed · 0:07 left\n"), std::string::npos) << text;
  EXPECT_NE(text.find("gaze-sim: 90% · 0:09 elapsed · 0:01 left\n"), std::string::npos) << text;
  EXPECT_NE(text.find("gaze-sim: 100% · 0:10 elapsed\n"), std::string::npos) << text;
  size_t lines = 0;
  for (char c : text) lines += c == '\n';
  EXPECT_EQ(lines, 9u);  // 20 … 90 % and the end
}

TEST(Progress, ATerminalLineIsRedrawnInPlaceAtMostFourTimesASecond) {
  Captured out;
  double now = 0.0;
  Progress p("render-bench", out.file, true, [&] { return now; });
  for (int i = 1; i <= 100; ++i) {
    now = 0.01 * i;  // 1 s, 100 updates
    p.update(i / 100.0);
  }
  p.finish();
  const std::string text = out.text();
  size_t redraws = 0;
  for (char c : text) redraws += c == '\r';
  EXPECT_LE(redraws, 6u) << text;  // every 0.25 s, and the last
  EXPECT_GE(redraws, 4u) << text;
  EXPECT_NE(text.find("\x1b[K"), std::string::npos);
  EXPECT_EQ(text.substr(text.rfind('\r')), "\rrender-bench: 100% · 0:01 elapsed\x1b[K\n");
}

TEST(Progress, ClearErasesTheTerminalLineForTheWorksOwnOutput) {
  Captured out;
  double now = 0.0;
  Progress p("render-bench", out.file, true, [&] { return now; });
  p.update(0.5);
  p.clear();
  EXPECT_EQ(out.text(), "\rrender-bench: 50% · 0:00 elapsed · 0:00 left\x1b[K\r\x1b[K");
  now = 0.1;  // within a quarter second, but the line was erased: drawn again at once
  p.update(0.6);
  EXPECT_NE(out.text().find("\x1b[K\r\x1b[K\rrender-bench: 60%"), std::string::npos) << out.text();
}

TEST(Progress, ClearWritesNothingToPlainOutput) {
  Captured out;
  double now = 0.0;
  Progress p("work", out.file, false, [&] { return now; });
  p.update(0.5);
  p.clear();
  EXPECT_EQ(out.text(), "");
}

TEST(Progress, QuietDrawsNothing) {
  Progress p = Progress::on_stderr("quiet", true);
  p.update(0.5);  // stderr is untouched (nothing to assert on but that this neither draws nor fails)
  p.finish();
  Captured out;
  Progress none("x", nullptr, true, [] { return 100.0; });
  none.update(0.5);
  none.finish();
  EXPECT_EQ(out.text(), "");
}

}  // namespace
}  // namespace mesen::app::cli
