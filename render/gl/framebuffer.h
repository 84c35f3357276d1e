// An off-screen framebuffer: one float colour texture (RGBA16F or RGBA32F) and a 32-bit float
// depth texture, read back as float RGBA.
#pragma once

#include <vector>

#include "render/gl/context.h"

namespace dusk::render {

class Framebuffer {
 public:
  Framebuffer(const GlContext& context, int width, int height, bool full_float = false);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;
  void bind() const;  // binds it and sets the viewport
  int width() const { return width_; }
  int height() const { return height_; }
  // RGBA floats, row 0 = the top of the image (GL's bottom row is flipped).
  std::vector<float> readColor() const;
  std::vector<float> readDepth() const;

 private:
  const GlApi& gl_;
  int width_, height_;
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
};

}  // namespace dusk::render
