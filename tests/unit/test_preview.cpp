// OpenColorIO previews: mid-grey through both views, as OpenColorIO's own ACES configs give.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "dusk/error.h"
#include "dusk/gl/context.h"
#include "dusk/gl/framebuffer.h"
#include "dusk/gl/shader.h"
#include "dusk/output/preview.h"

namespace dusk::output {

using namespace dusk::gl;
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

// shaders/display.frag with OpenColorIO's generated GLSL gives the CPU processor's 8-bit values
// (within one code value: float rounding on the GPU side) for colours from deep shadow to
// highlights far above 1, in both views, and applies the preview exposure.
TEST(Preview, GpuShaderMatchesTheCpuProcessor) {
  auto ctx = GlContext::create(GlBackend::kOsmesa);
  const GlApi& gl = ctx->gl();
  const int w = 64, h = 4;
  Image linear;
  linear.width = w;
  linear.height = h;
  linear.channels = {"R", "G", "B"};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float v = 1e-4f * std::pow(64.0f / 1e-4f, static_cast<float>(x) / (w - 1));  // 1e-4 .. 64
      const float tint[4][3] = {{1, 1, 1}, {1, 0.4f, 0.1f}, {0.2f, 0.5f, 1}, {0.1f, 1, 0.3f}};
      for (int c = 0; c < 3; ++c) linear.pixels.push_back(y == 0 && x == 0 ? 0.18f : v * tint[y][c]);
    }
  }
  Framebuffer source(*ctx, w, h, GL_RGBA32F, false);
  std::vector<float> rgba;
  // Framebuffer rows are read top first; upload bottom first so that row y stays row y.
  for (int y = h - 1; y >= 0; --y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 3; ++c) rgba.push_back(linear.at(x, y, static_cast<size_t>(c)));
      rgba.push_back(1.0f);
    }
  }
  gl.TextureSubImage2D(source.colorTexture(), 0, 0, 0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
  GLuint vao = 0;
  gl.CreateVertexArrays(1, &vao);
  for (const char* view : {"ACES 1.0 - SDR Video", "Un-tone-mapped"}) {
    for (float exposure : {1.0f, 2.0f}) {
      Preview preview(view);
      const std::string glsl = preview.glsl();
      ASSERT_FALSE(glsl.empty());
      Program display(*ctx, "fullscreen.vert", "display.frag", {}, {{"generated/ocio_display.glsl", glsl}});
      gl.ProgramUniform1i(display.id(), display.uniform("image0"), 0);
      gl.ProgramUniform1f(display.id(), display.uniform("exposure_scale"), exposure);
      Framebuffer target(*ctx, w, h, GL_RGBA8, false);
      target.bind();
      gl.UseProgram(display.id());
      gl.BindTextureUnit(0, source.colorTexture());
      gl.BindVertexArray(vao);
      gl.DrawArrays(GL_TRIANGLES, 0, 3);
      ctx->check("display");
      const std::vector<uint8_t> gpu = target.readBytes();
      Image scaled = linear;
      for (float& v : scaled.pixels) v *= exposure;
      const Image cpu = preview.apply(scaled);
      int worst = 0;
      for (size_t p = 0; p < cpu.pixelCount(); ++p) {
        for (size_t c = 0; c < 3; ++c) {
          const int expected = static_cast<int>(std::lround(cpu.pixels[p * 3 + c] * 255.0f));
          worst = std::max(worst, std::abs(expected - static_cast<int>(gpu[p * 4 + c])));
        }
        EXPECT_EQ(gpu[p * 4 + 3], 255);
      }
      EXPECT_LE(worst, 1) << view << " exposure " << exposure;
      if (exposure == 1.0f) {
        // Mid-grey: 0.355954 and 0.461356 are codes 91 and 118.
        EXPECT_EQ(gpu[0], std::string(view) == "Un-tone-mapped" ? 118 : 91) << view;
      }
    }
  }
  gl.DeleteVertexArrays(1, &vao);
}

}  // namespace
}  // namespace dusk::output
