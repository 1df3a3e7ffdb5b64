// Progress lines: to a file (not a terminal) they are plain lines, with step, time, rate and a
// final "done in"; counting mode names its items.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "orbita/core/progress.hpp"

namespace {
std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buf[512];
  while (std::fgets(buf, sizeof buf, f)) s += buf;
  return s;
}
}  // namespace

TEST(Progress, PlainLinesWhenNotATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  orbita::Progress p("run", 10.0, f, 0.0);
  EXPECT_FALSE(p.is_terminal());
  for (int i = 0; i <= 5; ++i) p.update(i, 2.0 * i);
  p.finish(5, 10.0);
  const std::string out = read_all(f);
  EXPECT_EQ(out.find('\r'), std::string::npos) << out;  // no in-place redraws in a log
  EXPECT_NE(out.find("run: step 5  t = 10 / 10 (100.0%)"), std::string::npos) << out;
  EXPECT_NE(out.find("steps/s"), std::string::npos) << out;
  EXPECT_NE(out.find("ETA"), std::string::npos) << out;
  EXPECT_NE(out.find("done in"), std::string::npos) << out;
  std::fclose(f);
}

TEST(Progress, CountingModeNamesItsItems) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  auto p = orbita::Progress::counting("render", "frame", 4, f, 0.0);
  p.update(0, 0);
  p.finish(4, 4);
  const std::string out = read_all(f);
  EXPECT_NE(out.find("render: frame 4 / 4 (100.0%)"), std::string::npos) << out;
  EXPECT_NE(out.find("frames/s"), std::string::npos) << out;
  std::fclose(f);
}

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(orbita::format_duration(12.34), "12.3s");
  EXPECT_EQ(orbita::format_duration(185), "3m05s");
  EXPECT_EQ(orbita::format_duration(3720), "1h02m");
  EXPECT_EQ(orbita::format_duration(-1), "--");
}
