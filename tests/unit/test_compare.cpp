// Image comparison: hand-made pairs with known differences, asserting metrics and verdicts.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dusk/diff/compare.h"
#include "dusk/diff/flip.h"

namespace dusk::diff {
namespace {

using ::testing::HasSubstr;

Image flat(int w, int h, std::vector<std::string> channels, float value) {
  Image img;
  img.width = w;
  img.height = h;
  img.channels = std::move(channels);
  img.pixels.assign(img.pixelCount() * img.channelCount(), value);
  return img;
}

float& px(Image& img, int x, int y, size_t c) {
  return img.pixels[(static_cast<size_t>(y) * img.width + x) * img.channelCount() + c];
}

TEST(Compare, IdenticalImagesPass) {
  Image a = flat(32, 16, {"R", "G", "B"}, 0.25f);
  diff::CompareResult r = diff::compareImages(a, a);
  EXPECT_EQ(r.verdict, diff::Verdict::kPass);
  EXPECT_EQ(r.mean, 0.0);
  EXPECT_EQ(r.rms, 0.0);
  EXPECT_TRUE(std::isinf(r.psnr));
  EXPECT_EQ(r.nfail, 0u);
  EXPECT_EQ(r.pixels, 512u);
  EXPECT_TRUE(r.problems.empty());
}

TEST(Compare, OnePixelOverHardfail) {
  Image a = flat(100, 100, {"R", "G", "B"}, 0.5f);
  Image b = a;
  px(b, 7, 3, 1) = 1.0f;
  diff::CompareResult r = diff::compareImages(a, b);
  EXPECT_EQ(r.nfail, 1u);  // 0.01% of the pixels: under failpercent 0.02 ...
  EXPECT_EQ(r.verdict, diff::Verdict::kFail);  // ... but 0.5 is over hardfail 0.012
  EXPECT_DOUBLE_EQ(r.max, 0.5);
  EXPECT_EQ(r.max_x, 7);
  EXPECT_EQ(r.max_y, 3);
  EXPECT_EQ(r.max_channel, "G");
  EXPECT_EQ(r.max_a, (std::vector<float>{0.5f, 0.5f, 0.5f}));
  EXPECT_EQ(r.max_b, (std::vector<float>{0.5f, 1.0f, 0.5f}));
  EXPECT_NEAR(r.mean, 0.5 / 30000.0, 1e-15);
  EXPECT_NEAR(r.rms, std::sqrt(0.25 / 30000.0), 1e-12);
  EXPECT_THAT(r.problems.back(), HasSubstr("hardfail"));

  diff::CompareOptions lenient;
  lenient.thresholds.hardfail = 1.0;
  EXPECT_EQ(diff::compareImages(a, b, lenient).verdict, diff::Verdict::kWarn);  // one warning pixel > 0% allowed
  lenient.thresholds.warnpercent = 0.02;
  EXPECT_EQ(diff::compareImages(a, b, lenient).verdict, diff::Verdict::kPass);
}

TEST(Compare, BoxOverFailpercent) {
  Image a = flat(100, 100, {"Y"}, 0.1f);
  Image b = a;
  for (int y = 40; y < 50; ++y) {
    for (int x = 20; x < 30; ++x) px(b, x, y, 0) = 0.108f;
  }
  diff::CompareResult r = diff::compareImages(a, b);
  EXPECT_EQ(r.nfail, 100u);
  EXPECT_DOUBLE_EQ(r.failPercent(), 1.0);
  EXPECT_NEAR(r.max, 0.008, 1e-6);
  EXPECT_EQ(r.verdict, diff::Verdict::kFail);
  EXPECT_THAT(r.problems[0], HasSubstr("100 pixels (1%) over the fail threshold 0.004, more than the 0.02% allowed"));
  diff::CompareOptions allow;
  allow.thresholds.failpercent = 1.0;  // exactly 1%: not more than allowed
  EXPECT_EQ(diff::compareImages(a, b, allow).verdict, diff::Verdict::kWarn);
}

TEST(Compare, UniformOffsetUnderTheThresholds) {
  Image a = flat(64, 64, {"R", "G", "B", "A"}, 0.5f);
  Image b = flat(64, 64, {"R", "G", "B", "A"}, 0.5f + 0.001953125f);  // 2^-9, exact in float
  diff::CompareResult r = diff::compareImages(a, b);
  EXPECT_EQ(r.verdict, diff::Verdict::kPass);
  EXPECT_DOUBLE_EQ(r.mean, 0.001953125);
  EXPECT_DOUBLE_EQ(r.rms, 0.001953125);
  EXPECT_NEAR(r.psnr, 20 * std::log10(512.0), 1e-9);
  EXPECT_EQ(r.nwarn, 0u);
  ASSERT_EQ(r.per_channel.size(), 4u);
  EXPECT_DOUBLE_EQ(r.per_channel[3].mean, 0.001953125);
}

TEST(Compare, ThresholdsAreStrict) {
  Image a = flat(10, 10, {"Y"}, 0.0f);
  Image b = flat(10, 10, {"Y"}, 0.25f);
  diff::CompareOptions o;
  o.thresholds.fail = 0.25;  // equal to the error: not over
  o.thresholds.warn = 0.25;
  o.thresholds.hardfail = 0.25;
  EXPECT_EQ(diff::compareImages(a, b, o).verdict, diff::Verdict::kPass);
  o.thresholds.fail = 0.2499;
  EXPECT_EQ(diff::compareImages(a, b, o).nfail, 100u);
  EXPECT_EQ(diff::compareImages(a, b, o).verdict, diff::Verdict::kFail);
}

TEST(Compare, WarnWithoutAnyFailingPixel) {
  // OIIO 2.4's idiff says PASS here; the documented semantics say WARN.
  Image a = flat(20, 20, {"R", "G", "B"}, 0.5f);
  Image b = flat(20, 20, {"R", "G", "B"}, 0.505f);
  diff::CompareOptions o;
  o.thresholds.fail = 0.01;
  o.thresholds.hardfail = 0.1;
  o.thresholds.warn = 0.001;
  diff::CompareResult r = diff::compareImages(a, b, o);
  EXPECT_EQ(r.nfail, 0u);
  EXPECT_EQ(r.nwarn, 400u);
  EXPECT_EQ(r.verdict, diff::Verdict::kWarn);
  EXPECT_THAT(r.problems[0], HasSubstr("400 pixels (100%) over the warn threshold 0.001"));
  o.thresholds.hardwarn = 0.004;  // any error over hardwarn warns too
  o.thresholds.warnpercent = 100;
  EXPECT_EQ(diff::compareImages(a, b, o).verdict, diff::Verdict::kWarn);
}

TEST(Compare, SizeMismatch) {
  diff::CompareResult r = diff::compareImages(flat(10, 10, {"Y"}, 0), flat(10, 11, {"Y"}, 0));
  EXPECT_EQ(r.verdict, diff::Verdict::kFail);
  EXPECT_FALSE(r.comparable);
  EXPECT_EQ(r.problems[0], "size mismatch: A is 10x10, B is 10x11");
}

TEST(Compare, ChannelMismatchAndSelection) {
  Image rgb = flat(8, 8, {"R", "G", "B"}, 0.5f);
  Image rgba = flat(8, 8, {"R", "G", "B", "A"}, 0.5f);
  diff::CompareResult r = diff::compareImages(rgb, rgba);
  EXPECT_EQ(r.verdict, diff::Verdict::kFail);
  EXPECT_EQ(r.problems[0], "channel mismatch: A has 3 (R,G,B), B has 4 (R,G,B,A)");
  diff::CompareOptions o;
  o.channels = {"R", "G", "B"};
  EXPECT_EQ(diff::compareImages(rgb, rgba, o).verdict, diff::Verdict::kPass);
  o.channels = {"Z"};
  EXPECT_THAT(diff::compareImages(rgb, rgba, o).problems[0], HasSubstr("channel Z is missing in A"));
  // The same channels in another order compare by name.
  Image bgr = flat(8, 8, {"B", "G", "R"}, 0.5f);
  for (size_t p = 0; p < 64; ++p) bgr.pixels[p * 3] = 0.9f;  // B
  for (size_t p = 0; p < 64; ++p) rgb.pixels[p * 3 + 2] = 0.9f;
  EXPECT_EQ(diff::compareImages(rgb, bgr).verdict, diff::Verdict::kPass);
}

TEST(Compare, NanAndInfAreCountedAndNeverSilentlyEqual) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  Image a = flat(10, 10, {"R", "G", "B"}, 0.5f);
  Image b = a;
  px(a, 1, 1, 0) = nan;
  px(b, 2, 2, 1) = inf;
  diff::CompareResult r = diff::compareImages(a, b);
  EXPECT_EQ(r.nonfinite_a, 1u);
  EXPECT_EQ(r.nonfinite_b, 1u);
  EXPECT_EQ(r.nonfinite_pixels, 2u);
  EXPECT_EQ(r.nfail, 2u);
  EXPECT_EQ(r.verdict, diff::Verdict::kFail);
  EXPECT_THAT(r.problems[0], HasSubstr("2 pixels have NaN or Inf values that differ"));
  EXPECT_EQ(r.per_channel[0].nonfinite, 1u);
  EXPECT_EQ(r.mean, 0.0);  // non-finite values are not averaged
  // The same NaN on both sides is reported, not a difference.
  Image c = flat(10, 10, {"R", "G", "B"}, 0.5f);
  px(c, 1, 1, 0) = nan;
  diff::CompareResult same = diff::compareImages(c, c);
  EXPECT_EQ(same.nonfinite_a, 1u);
  EXPECT_EQ(same.nonfinite_pixels, 0u);
  EXPECT_EQ(same.verdict, diff::Verdict::kPass);
}

TEST(Compare, AlphaModesAndScale) {
  Image a = flat(4, 4, {"R", "G", "B", "A"}, 0.0f);
  Image b = a;
  for (size_t p = 0; p < 16; ++p) b.pixels[p * 4] = 0.7f;  // red differs where alpha is 0
  diff::CompareOptions o;
  EXPECT_EQ(diff::compareImages(a, b, o).verdict, diff::Verdict::kFail);
  o.alpha = diff::AlphaMode::kPremultiply;
  EXPECT_EQ(diff::compareImages(a, b, o).verdict, diff::Verdict::kPass);
  Image c = a;
  for (size_t p = 0; p < 16; ++p) c.pixels[p * 4 + 3] = 1.0f;  // only alpha differs
  o.alpha = diff::AlphaMode::kIgnore;
  diff::CompareResult r = diff::compareImages(a, c, o);
  EXPECT_EQ(r.verdict, diff::Verdict::kPass);
  EXPECT_EQ(r.channels, (std::vector<std::string>{"R", "G", "B"}));

  Image hdr_a = flat(4, 4, {"Y"}, 1000.0f), hdr_b = flat(4, 4, {"Y"}, 1001.0f);
  EXPECT_EQ(diff::compareImages(hdr_a, hdr_b).verdict, diff::Verdict::kFail);
  diff::CompareOptions scaled;
  scaled.scale = 0.001;
  diff::CompareResult rs = diff::compareImages(hdr_a, hdr_b, scaled);
  EXPECT_NEAR(rs.max, 0.001, 1e-9);
  EXPECT_EQ(rs.verdict, diff::Verdict::kPass);
}

TEST(Compare, DifferenceImage) {
  Image a = flat(4, 2, {"R", "G"}, 0.5f);
  Image b = a;
  px(b, 1, 1, 1) = 0.75f;
  px(b, 0, 0, 0) = 0.625f;
  Image d = diff::differenceImage(a, b, {}, 0.0);  // auto: the largest difference becomes 1
  ASSERT_EQ(d.channels, (std::vector<std::string>{"R", "G"}));
  EXPECT_FLOAT_EQ(d.at(1, 1, 1), 1.0f);
  EXPECT_FLOAT_EQ(d.at(0, 0, 0), 0.5f);
  EXPECT_FLOAT_EQ(d.at(2, 0, 0), 0.0f);
  Image d10 = diff::differenceImage(a, b, {}, 10.0);
  EXPECT_FLOAT_EQ(d10.at(1, 1, 1), 2.5f);
}

TEST(Flip, IdenticalImagesHaveZeroError) {
  std::vector<float> img(24 * 16 * 3);
  for (size_t i = 0; i < img.size(); ++i) img[i] = static_cast<float>((i * 37) % 100) / 100.0f;
  diff::FlipResult r = diff::flipLdr(img, img, 24, 16);
  EXPECT_EQ(r.map.size(), 24u * 16u);
  EXPECT_EQ(r.max, 0.0);
  diff::FlipResult h = diff::flipHdr(img, img, 24, 16);
  EXPECT_EQ(h.max, 0.0);
  EXPECT_GE(h.exposures, 2);
}

TEST(Flip, BlackVersusWhiteIsTheLargestError) {
  std::vector<float> black(16 * 16 * 3, 0.0f), white(16 * 16 * 3, 1.0f), grey(16 * 16 * 3, 0.2f);
  diff::FlipResult bw = diff::flipLdr(black, white, 16, 16);
  diff::FlipResult bg = diff::flipLdr(black, grey, 16, 16);
  EXPECT_GT(bw.mean, 0.9);
  EXPECT_LE(bw.max, 1.0);
  EXPECT_GT(bw.mean, bg.mean);
  EXPECT_GT(bg.mean, 0.0);
  EXPECT_DOUBLE_EQ(bw.median, bw.map[0]);  // a flat difference: median = every pixel
}

TEST(Flip, ResultDoesNotDependOnJobs) {
  std::vector<float> a(40 * 30 * 3), b(40 * 30 * 3);
  for (size_t i = 0; i < a.size(); ++i) {
    a[i] = static_cast<float>((i * 13) % 17) / 17.0f;
    b[i] = static_cast<float>((i * 7) % 19) / 19.0f;
  }
  diff::FlipOptions one, four;
  four.jobs = 4;
  EXPECT_EQ(diff::flipLdr(a, b, 40, 30, one).map, diff::flipLdr(a, b, 40, 30, four).map);
  EXPECT_EQ(diff::flipHdr(a, b, 40, 30, one).map, diff::flipHdr(a, b, 40, 30, four).map);
}

}  // namespace
}  // namespace dusk::diff
