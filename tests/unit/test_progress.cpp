// Progress lines (dusk/progress.h): one line per finished item in logs, started items at a bounded
// rate (a long frame shows its samples), a live line on a terminal, nothing when off.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "dusk/progress.h"

namespace dusk {
namespace {

// What `run` printed through a Progress writing to a temp file.
template <typename Run>
std::string output(ProgressMode mode, double line_interval, Run run) {
  std::FILE* f = std::tmpfile();
  {
    Progress p(mode, 2, f, line_interval);
    run(p);
  }
  std::rewind(f);
  std::string text;
  for (int c; (c = std::fgetc(f)) != EOF;) text += static_cast<char>(c);
  std::fclose(f);
  return text;
}

void frame(Progress& p) {
  p.started("frame 0");
  p.started("frame 0, sample 2/4");
  p.finished("frame 0", "1.00 s");
}

TEST(Progress, LinesForFinishedItems) {
  EXPECT_EQ(output(ProgressMode::kLines, 3600, frame), "[1/2] frame 0 1.00 s\n");  // started: within the interval
}

TEST(Progress, StartedItemsAtABoundedRateInLogs) {
  // With no wait between lines every started item (each sample of a long frame) prints.
  EXPECT_EQ(output(ProgressMode::kLines, 0, frame), "[0/2] frame 0 ...\n[0/2] frame 0, sample 2/4 ...\n[1/2] frame 0 1.00 s\n");
}

TEST(Progress, LiveLineAndOff) {
  const std::string live = output(ProgressMode::kLive, 3600, frame);
  EXPECT_NE(live.find("\r\x1b[K[0/2] frame 0, sample 2/4 ..."), std::string::npos);
  EXPECT_NE(live.find("\r\x1b[K[1/2] frame 0 1.00 s"), std::string::npos);
  EXPECT_EQ(output(ProgressMode::kOff, 0, frame), "");
}

TEST(Progress, ModeFromTheOption) {
  EXPECT_EQ(progressModeFor("auto", false, true), ProgressMode::kLive);
  EXPECT_EQ(progressModeFor("auto", false, false), ProgressMode::kLines);
  EXPECT_EQ(progressModeFor("always", true, false), ProgressMode::kOff);
  EXPECT_EQ(progressModeFor("never", false, true), ProgressMode::kOff);
}

}  // namespace
}  // namespace dusk
