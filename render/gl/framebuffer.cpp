#include "render/gl/framebuffer.h"

#include <fmt/format.h>

#include "bake/core/error.h"

namespace dusk::render {

Framebuffer::Framebuffer(const GlContext& context, int width, int height, bool full_float)
    : gl_(context.gl()), width_(width), height_(height) {
  gl_.CreateTextures(GL_TEXTURE_2D, 1, &color_);
  gl_.TextureStorage2D(color_, 1, full_float ? GL_RGBA32F : GL_RGBA16F, width, height);
  gl_.CreateTextures(GL_TEXTURE_2D, 1, &depth_);
  gl_.TextureStorage2D(depth_, 1, GL_DEPTH_COMPONENT32F, width, height);
  gl_.CreateFramebuffers(1, &fbo_);
  gl_.NamedFramebufferTexture(fbo_, GL_COLOR_ATTACHMENT0, color_, 0);
  gl_.NamedFramebufferTexture(fbo_, GL_DEPTH_ATTACHMENT, depth_, 0);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0};
  gl_.NamedFramebufferDrawBuffers(fbo_, 1, buffers);
  GLenum status = gl_.CheckNamedFramebufferStatus(fbo_, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw runtimeError(fmt::format("cannot make a {}x{} {} framebuffer (status 0x{:04x})", width, height, full_float ? "RGBA32F" : "RGBA16F", status));
  }
  context.check("framebuffer creation");
}

Framebuffer::~Framebuffer() {
  gl_.DeleteFramebuffers(1, &fbo_);
  gl_.DeleteTextures(1, &color_);
  gl_.DeleteTextures(1, &depth_);
}

void Framebuffer::bind() const {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_);
  gl_.Viewport(0, 0, width_, height_);
}

namespace {

std::vector<float> flipRows(std::vector<float> v, int width, int height, int channels) {
  const size_t row = static_cast<size_t>(width) * channels;
  for (int y = 0; y < height / 2; ++y) {
    std::swap_ranges(v.begin() + static_cast<long>(row * y), v.begin() + static_cast<long>(row * (y + 1)),
                     v.begin() + static_cast<long>(row * (height - 1 - y)));
  }
  return v;
}

}  // namespace

std::vector<float> Framebuffer::readColor() const {
  std::vector<float> v(static_cast<size_t>(width_) * height_ * 4);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.GetTextureImage(color_, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(v.size() * sizeof(float)), v.data());
  return flipRows(std::move(v), width_, height_, 4);
}

std::vector<float> Framebuffer::readDepth() const {
  std::vector<float> v(static_cast<size_t>(width_) * height_);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.GetTextureImage(depth_, 0, GL_DEPTH_COMPONENT, GL_FLOAT, static_cast<GLsizei>(v.size() * sizeof(float)), v.data());
  return flipRows(std::move(v), width_, height_, 1);
}

}  // namespace dusk::render
