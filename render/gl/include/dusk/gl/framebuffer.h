// An off-screen framebuffer: one colour texture (RGBA16F, RGBA32F or RGBA8) and, optionally, a
// 32-bit float depth texture; read back with row 0 at the top of the image.
#pragma once

#include <cstdint>
#include <vector>

#include "dusk/gl/context.h"

namespace dusk::gl {

class Framebuffer {
 public:
  // color_format: GL_RGBA16F, GL_RGBA32F or GL_RGBA8 (display-encoded previews).
  Framebuffer(const GlContext& context, int width, int height, GLenum color_format = GL_RGBA16F, bool depth = true);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;
  void bind() const;  // binds it and sets the viewport
  int width() const { return width_; }
  int height() const { return height_; }
  GLuint colorTexture() const { return color_; }
  GLuint depthTexture() const { return depth_; }  // 0 without depth
  // RGBA floats (any colour format: RGBA8 as 0..1).
  std::vector<float> readColor() const;
  // RGBA bytes (for RGBA8 targets).
  std::vector<uint8_t> readBytes() const;
  std::vector<float> readDepth() const;

 private:
  const GlApi& gl_;
  int width_, height_;
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
};

}  // namespace dusk::gl
