// Frame patterns and ranges.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dusk/error.h"
#include "dusk/frames.h"

namespace dusk {
namespace {

TEST(Frames, Patterns) {
  auto p = parseFramePattern("out/island.####.exr");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->name(7), "out/island.0007.exr");
  EXPECT_EQ(p->name(12345), "out/island.12345.exr");
  EXPECT_EQ(parseFramePattern("a_%04d.png")->name(3), "a_0003.png");
  EXPECT_EQ(parseFramePattern("a_%d.png")->name(3), "a_3.png");
  EXPECT_EQ(parseFramePattern("##.exr")->name(5), "05.exr");
  EXPECT_FALSE(parseFramePattern("still.exr"));
}

TEST(Frames, Ranges) {
  EXPECT_EQ(parseFrameRange("3", "--frames"), (std::vector<long>{3}));
  EXPECT_EQ(parseFrameRange("1-4", "--frames"), (std::vector<long>{1, 2, 3, 4}));
  EXPECT_EQ(parseFrameRange("1-10x3", "--frames"), (std::vector<long>{1, 4, 7, 10}));
  EXPECT_THROW(parseFrameRange("5-1", "--frames"), Error);
  EXPECT_THROW(parseFrameRange("1-4x0", "--frames"), Error);
  // Checked before the list is made: a huge range fails at once (it used to allocate gigabytes).
  EXPECT_THROW(parseFrameRange("0-999999999", "--frames", 47), Error);
  EXPECT_THROW(parseFrameRange("0-999999999", "--frames"), Error);
  EXPECT_EQ(parseFrameRange("0-99999x99999", "--frames").size(), 2u);
  try {
    parseFrameRange("a-b", "--frames");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.exitCode(), ExitCode::kUsage);
    EXPECT_THAT(e.what(), ::testing::HasSubstr("--frames a-b: expected A-B, A-BxS or N"));
  }
}

}  // namespace
}  // namespace dusk
