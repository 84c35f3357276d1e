// OpenColorIO previews: mid-grey through both views, as OpenColorIO's own ACES configs give.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "bake/core/error.h"
#include "render/output/preview.h"

namespace dusk::render {
namespace {

Image grey(float v, bool alpha) {
  Image img;
  img.width = 2;
  img.height = 1;
  img.channels = alpha ? std::vector<std::string>{"R", "G", "B", "A"} : std::vector<std::string>{"R", "G", "B"};
  img.pixels.assign(2 * img.channels.size(), v);
  if (alpha) img.pixels[3] = img.pixels[7] = 0.5f;
  return img;
}

TEST(Preview, MidGreyThroughTheAcesSdrVideoView) {
  Image out = Preview("ACES 1.0 - SDR Video").apply(grey(0.18f, false));
  for (float v : out.pixels) EXPECT_NEAR(v, 0.355954f, 5e-6f);
}

TEST(Preview, MidGreyThroughTheUntoneMappedView) {
  Image out = Preview("Un-tone-mapped").apply(grey(0.18f, true));
  EXPECT_NEAR(out.pixels[0], 0.461356f, 5e-6f);
  EXPECT_EQ(out.pixels[3], 0.5f);  // alpha passes through
}

TEST(Preview, DefaultViewTonemapsHighlightsAndClipsToTheDisplay) {
  Preview aces;
  EXPECT_EQ(aces.views(), (std::vector<std::string>{"ACES 1.0 - SDR Video", "Un-tone-mapped"}));
  Image bright = aces.apply(grey(4.0f, false));
  EXPECT_GT(bright.pixels[0], 0.9f);
  EXPECT_LE(bright.pixels[0], 1.0f);
  Image clipped = Preview("Un-tone-mapped").apply(grey(4.0f, false));
  EXPECT_EQ(clipped.pixels[0], 1.0f);
  EXPECT_THROW(Preview("Filmic"), Error);
}

}  // namespace
}  // namespace dusk::render
