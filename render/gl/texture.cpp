#include "dusk/gl/texture.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "dusk/error.h"

namespace dusk::gl {

std::vector<float> rgbaOf(const Image& img, const std::vector<std::string>& names) {
  std::vector<float> out(img.pixelCount() * 4);
  std::vector<std::optional<size_t>> idx;
  for (const std::string& n : names) idx.push_back(img.channelIndex(n));
  for (size_t p = 0; p < img.pixelCount(); ++p) {
    for (size_t c = 0; c < 4; ++c) {
      out[p * 4 + c] = c < idx.size() && idx[c] ? img.pixels[p * img.channelCount() + *idx[c]] : (c == 3 ? 1.0f : 0.0f);
    }
  }
  return out;
}

namespace {

GLsizei mipLevels(int width, int height) { return 1 + static_cast<GLsizei>(std::floor(std::log2(std::max(width, height)))); }

}  // namespace

Texture texture2D(const GlApi& gl, const Image& img, const std::vector<std::string>& channels, GLenum format, GLenum wrap_u, GLenum wrap_v,
                  bool mipmaps) {
  Texture texture = createTexture(gl, GL_TEXTURE_2D);
  const GLuint t = texture.id();
  gl.TextureStorage2D(t, mipmaps ? mipLevels(img.width, img.height) : 1, format, img.width, img.height);
  std::vector<float> data = rgbaOf(img, channels);
  gl.TextureSubImage2D(t, 0, 0, 0, img.width, img.height, GL_RGBA, GL_FLOAT, data.data());
  if (mipmaps) gl.GenerateTextureMipmap(t);
  gl.TextureParameteri(t, GL_TEXTURE_MIN_FILTER, mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  gl.TextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TextureParameteri(t, GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap_u));
  gl.TextureParameteri(t, GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap_v));
  return texture;
}

Texture textureArray(const GlApi& gl, const std::vector<const Image*>& layers, const std::vector<std::string>& channels, GLenum format) {
  if (layers.empty()) throw runtimeError("a texture array needs at least one layer");
  const int w = layers[0]->width, h = layers[0]->height;
  Texture texture = createTexture(gl, GL_TEXTURE_2D_ARRAY);
  const GLuint t = texture.id();
  gl.TextureStorage3D(t, mipLevels(w, h), format, w, h, static_cast<GLsizei>(layers.size()));
  for (size_t i = 0; i < layers.size(); ++i) {
    if (layers[i]->width != w || layers[i]->height != h) {
      throw runtimeError(fmt::format("texture array layer {} is {}x{}, layer 0 {}x{}", i, layers[i]->width, layers[i]->height, w, h));
    }
    std::vector<float> data = rgbaOf(*layers[i], channels);
    gl.TextureSubImage3D(t, 0, 0, 0, static_cast<GLint>(i), w, h, 1, GL_RGBA, GL_FLOAT, data.data());
  }
  gl.GenerateTextureMipmap(t);
  gl.TextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  gl.TextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TextureParameteri(t, GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl.TextureParameteri(t, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return texture;
}

}  // namespace dusk::gl
