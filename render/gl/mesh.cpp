#include "dusk/gl/mesh.h"

#include "dusk/check.h"

namespace dusk::gl {

void GpuMesh::upload(const GlApi& gl, const float* data, size_t floats, int components, const std::vector<uint32_t>& indices) {
  DUSK_CHECK(!gl_, "GpuMesh::upload: already uploaded");
  gl_ = &gl;
  gl.CreateVertexArrays(1, &vao_);
  gl.CreateBuffers(1, &vertices_);
  gl.NamedBufferData(vertices_, static_cast<GLsizeiptr>(floats * sizeof(float)), data, GL_STATIC_DRAW);
  gl.VertexArrayVertexBuffer(vao_, 0, vertices_, 0, static_cast<GLsizei>(components * sizeof(float)));
  gl.VertexArrayAttribFormat(vao_, 0, components, GL_FLOAT, GL_FALSE, 0);
  gl.VertexArrayAttribBinding(vao_, 0, 0);
  gl.EnableVertexArrayAttrib(vao_, 0);
  gl.CreateBuffers(1, &indices_);
  gl.NamedBufferData(indices_, static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)), indices.data(), GL_STATIC_DRAW);
  gl.VertexArrayElementBuffer(vao_, indices_);
  count_ = static_cast<GLsizei>(indices.size());
}

void GpuMesh::uploadInstances(const std::vector<float>& data, int vec4s_per_instance) {
  DUSK_CHECK(gl_ && !instance_buffer_, "GpuMesh::uploadInstances: upload the mesh first, once");
  const GlApi& gl = *gl_;
  gl.CreateBuffers(1, &instance_buffer_);
  gl.NamedBufferData(instance_buffer_, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  const GLsizei stride = static_cast<GLsizei>(vec4s_per_instance * 4 * sizeof(float));
  gl.VertexArrayVertexBuffer(vao_, 1, instance_buffer_, 0, stride);
  gl.VertexArrayBindingDivisor(vao_, 1, 1);
  for (int k = 0; k < vec4s_per_instance; ++k) {
    const GLuint location = static_cast<GLuint>(1 + k);
    gl.VertexArrayAttribFormat(vao_, location, 4, GL_FLOAT, GL_FALSE, static_cast<GLuint>(k * 4 * sizeof(float)));
    gl.VertexArrayAttribBinding(vao_, location, 1);
    gl.EnableVertexArrayAttrib(vao_, location);
  }
  instance_count_ = static_cast<GLsizei>(data.size() / static_cast<size_t>(vec4s_per_instance * 4));
}

void GpuMesh::draw() const {
  gl_->BindVertexArray(vao_);
  gl_->DrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
}

void GpuMesh::drawInstanced(GLsizei instances) const {
  gl_->BindVertexArray(vao_);
  gl_->DrawElementsInstanced(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr, instances);
}

GpuMesh::~GpuMesh() {
  if (!gl_) return;
  gl_->DeleteVertexArrays(1, &vao_);
  GLuint b[] = {vertices_, indices_, instance_buffer_};
  gl_->DeleteBuffers(instance_buffer_ ? 3 : 2, b);
}

}  // namespace dusk::gl
