// GL object names with owners: move-only handles that delete their object (through the context's
// GL functions) when they go, so that a constructor that throws halfway leaks nothing and no
// class keeps a hand-written delete list. The context must outlive every handle made with it.
//
//   Texture t = createTexture(gl, GL_TEXTURE_2D);  // glCreateTextures
//   gl.TextureStorage2D(t.id(), ...);
#pragma once

#include <utility>
#include <vector>

#include "dusk/gl/gl_api.h"

namespace dusk::gl {

template <class Traits>
class Handle {
 public:
  Handle() = default;
  Handle(const GlApi& gl, GLuint id) : gl_(&gl), id_(id) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : gl_(o.gl_), id_(std::exchange(o.id_, 0)) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      gl_ = o.gl_;
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() {
    if (id_ != 0) Traits::destroy(*gl_, id_);
    id_ = 0;
  }

 private:
  const GlApi* gl_ = nullptr;
  GLuint id_ = 0;
};

struct TextureTraits {
  static void destroy(const GlApi& gl, GLuint id) { gl.DeleteTextures(1, &id); }
};
struct BufferTraits {
  static void destroy(const GlApi& gl, GLuint id) { gl.DeleteBuffers(1, &id); }
};
struct VertexArrayTraits {
  static void destroy(const GlApi& gl, GLuint id) { gl.DeleteVertexArrays(1, &id); }
};
struct FramebufferTraits {
  static void destroy(const GlApi& gl, GLuint id) { gl.DeleteFramebuffers(1, &id); }
};
struct ProgramTraits {
  static void destroy(const GlApi& gl, GLuint id) { gl.DeleteProgram(id); }
};
struct ShaderTraits {
  static void destroy(const GlApi& gl, GLuint id) { gl.DeleteShader(id); }
};

using Texture = Handle<TextureTraits>;
using Buffer = Handle<BufferTraits>;
using VertexArray = Handle<VertexArrayTraits>;
using FramebufferObject = Handle<FramebufferTraits>;
using ProgramObject = Handle<ProgramTraits>;
using ShaderObject = Handle<ShaderTraits>;

inline Texture createTexture(const GlApi& gl, GLenum target) {
  GLuint id = 0;
  gl.CreateTextures(target, 1, &id);
  return {gl, id};
}
inline Buffer createBuffer(const GlApi& gl) {
  GLuint id = 0;
  gl.CreateBuffers(1, &id);
  return {gl, id};
}
inline VertexArray createVertexArray(const GlApi& gl) {
  GLuint id = 0;
  gl.CreateVertexArrays(1, &id);
  return {gl, id};
}
inline FramebufferObject createFramebuffer(const GlApi& gl) {
  GLuint id = 0;
  gl.CreateFramebuffers(1, &id);
  return {gl, id};
}

// A fixed set of query objects (GL timestamps), deleted together.
class QueryPool {
 public:
  QueryPool(const GlApi& gl, GLenum target, int count) : gl_(gl), ids_(static_cast<size_t>(count)) {
    gl_.CreateQueries(target, count, ids_.data());
  }
  ~QueryPool() { gl_.DeleteQueries(static_cast<GLsizei>(ids_.size()), ids_.data()); }
  QueryPool(const QueryPool&) = delete;
  QueryPool& operator=(const QueryPool&) = delete;
  const GLuint* data() const { return ids_.data(); }
  int size() const { return static_cast<int>(ids_.size()); }

 private:
  const GlApi& gl_;
  std::vector<GLuint> ids_;
};

}  // namespace dusk::gl
