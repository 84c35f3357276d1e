// An off-screen framebuffer: one colour texture (RGBA16F, RGBA32F or RGBA8) and, optionally, a
// 32-bit float depth texture; read back with row 0 at the top of the image.
#pragma once

#include <cstdint>
#include <vector>

#include "dusk/gl/context.h"
#include "dusk/gl/object.h"

namespace dusk::gl {

class Framebuffer {
 public:
  // color_format: GL_RGBA16F, GL_RGBA32F or GL_RGBA8 (display-encoded previews).
  Framebuffer(const GlContext& context, int width, int height, GLenum color_format = GL_RGBA16F, bool depth = true);
  Framebuffer(Framebuffer&&) noexcept = default;
  void bind() const;  // binds it and sets the viewport
  int width() const { return width_; }
  int height() const { return height_; }
  GLuint colorTexture() const { return color_.id(); }
  GLuint depthTexture() const { return depth_.id(); }  // 0 without depth
  // RGBA floats (any colour format: RGBA8 as 0..1).
  std::vector<float> readColor() const;
  // RGBA bytes (for RGBA8 targets).
  std::vector<uint8_t> readBytes() const;
  std::vector<float> readDepth() const;

 private:
  const GlApi* gl_;
  int width_, height_;
  Texture color_, depth_;
  FramebufferObject fbo_;
};

}  // namespace dusk::gl
