// EXR writing, reading and inspection.
#include <gtest/gtest.h>

#include "dusk/error.h"
#include "dusk/hash.h"
#include "dusk/io/exr_io.h"
#include "test_support.h"

namespace dusk::io {
namespace {

Image gradient(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.channels = {"R", "G", "B", "A"};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      img.pixels.insert(img.pixels.end(), {x / float(w), y / float(h), 0.25f, 1.0f});
    }
  }
  img.attributes = {{"generator", std::string("test")}, {"seed", 42}, {"scale", 1.5f}};
  return img;
}

TEST(Exr, RoundTripFloatAndAttributes) {
  test::TempDir dir;
  Image img = gradient(17, 9);
  std::array<float, 16> m{};
  for (size_t i = 0; i < 16; ++i) m[i] = static_cast<float>(i) * 0.5f - 3.0f;
  img.matrices["worldToCamera"] = m;
  writeExr(dir / "a.exr", img);
  Image back = readExr(dir / "a.exr");
  EXPECT_EQ(back.width, 17);
  EXPECT_EQ(back.height, 9);
  // EXR stores channels sorted by name; readExr puts R, G, B, A first again.
  EXPECT_EQ(back.channels, (std::vector<std::string>{"R", "G", "B", "A"}));
  EXPECT_EQ(back.pixels, img.pixels);
  EXPECT_EQ(std::get<int>(back.attributes["seed"]), 42);
  EXPECT_EQ(std::get<float>(back.attributes["scale"]), 1.5f);
  EXPECT_EQ(std::get<std::string>(back.attributes["generator"]), "test");
  EXPECT_EQ(back.matrices, img.matrices);  // standard matrices by name, row-major
}

TEST(Exr, InspectReportsPartsChannelsCompressionAndDuskAttributes) {
  test::TempDir dir;
  ExrOptions options;
  options.half = true;
  options.compression = "piz";
  writeExr(dir / "h.exr", gradient(8, 4), options);
  std::vector<ExrPartInfo> parts = inspectExr(dir / "h.exr");
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].width, 8);
  EXPECT_EQ(parts[0].height, 4);
  EXPECT_EQ(parts[0].compression, "piz");
  EXPECT_FALSE(parts[0].tiled);
  EXPECT_EQ(parts[0].channels, (std::vector<std::string>{"A half", "B half", "G half", "R half"}));
  EXPECT_EQ(parts[0].dusk_attributes.at("dusk:seed"), "42");
  EXPECT_EQ(parts[0].dusk_attributes.at("dusk:generator"), "test");
  EXPECT_EQ(parts[0].dusk_attributes.size(), 3u);
}

TEST(Exr, WritingIsDeterministic) {
  test::TempDir dir;
  writeExr(dir / "a.exr", gradient(64, 64));
  writeExr(dir / "b.exr", gradient(64, 64));
  EXPECT_EQ(hashFile(dir / "a.exr"), hashFile(dir / "b.exr"));
}

TEST(Exr, ErrorsNameTheFile) {
  test::TempDir dir;
  Image bad = gradient(4, 4);
  bad.pixels.pop_back();
  EXPECT_THROW(writeExr(dir / "bad.exr", bad), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.exr"));
  ExrOptions unknown;
  unknown.compression = "zstd";
  EXPECT_THROW(writeExr(dir / "c.exr", gradient(4, 4), unknown), Error);
  try {
    inspectExr(dir / "none.exr");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("none.exr"), std::string::npos);
  }
}

}  // namespace
}  // namespace dusk::io
