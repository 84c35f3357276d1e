#include "dusk/gl/framebuffer.h"

#include <fmt/format.h>

#include <stdexcept>
#include <string_view>

#include "dusk/check.h"
#include "dusk/error.h"

namespace dusk::gl {

namespace {

const char* formatName(GLenum format) {
  switch (format) {
    case GL_RGBA16F: return "RGBA16F";
    case GL_RGBA32F: return "RGBA32F";
    case GL_RGBA8: return "RGBA8";
    default: return "unsupported";
  }
}

}  // namespace

Framebuffer::Framebuffer(const GlContext& context, int width, int height, GLenum color_format, bool depth)
    : gl_(&context.gl()), width_(width), height_(height) {
  const GlApi& gl = *gl_;
  if (std::string_view(formatName(color_format)) == "unsupported") {
    DUSK_CHECK(false, "Framebuffer: colour format 0x{:04x}", color_format);
  }
  color_ = createTexture(gl, GL_TEXTURE_2D);
  gl.TextureStorage2D(color_.id(), 1, color_format, width, height);
  gl.TextureParameteri(color_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TextureParameteri(color_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TextureParameteri(color_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TextureParameteri(color_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  fbo_ = createFramebuffer(gl);
  gl.NamedFramebufferTexture(fbo_.id(), GL_COLOR_ATTACHMENT0, color_.id(), 0);
  if (depth) {
    depth_ = createTexture(gl, GL_TEXTURE_2D);
    gl.TextureStorage2D(depth_.id(), 1, GL_DEPTH_COMPONENT32F, width, height);
    gl.NamedFramebufferTexture(fbo_.id(), GL_DEPTH_ATTACHMENT, depth_.id(), 0);
  }
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0};
  gl.NamedFramebufferDrawBuffers(fbo_.id(), 1, buffers);
  GLenum status = gl.CheckNamedFramebufferStatus(fbo_.id(), GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw runtimeError(fmt::format("cannot make a {}x{} {} framebuffer (status 0x{:04x})", width, height, formatName(color_format), status));
  }
  context.check("framebuffer creation");
}

void Framebuffer::bind() const {
  gl_->BindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  gl_->Viewport(0, 0, width_, height_);
}

namespace {

template <typename T>
std::vector<T> flipRows(std::vector<T> v, int width, int height, int channels) {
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
  gl_->PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_->GetTextureImage(color_.id(), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(v.size() * sizeof(float)), v.data());
  return flipRows(std::move(v), width_, height_, 4);
}

std::vector<uint8_t> Framebuffer::readBytes() const {
  std::vector<uint8_t> v(static_cast<size_t>(width_) * height_ * 4);
  gl_->PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_->GetTextureImage(color_.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(v.size()), v.data());
  return flipRows(std::move(v), width_, height_, 4);
}

std::vector<float> Framebuffer::readDepth() const {
  DUSK_CHECK(static_cast<bool>(depth_), "Framebuffer::readDepth: no depth attachment");
  std::vector<float> v(static_cast<size_t>(width_) * height_);
  gl_->PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_->GetTextureImage(depth_.id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, static_cast<GLsizei>(v.size() * sizeof(float)), v.data());
  return flipRows(std::move(v), width_, height_, 1);
}

}  // namespace dusk::gl
