#include "dusk/gl/mesh.h"

#include "dusk/check.h"

namespace dusk::gl {

void GpuMesh::upload(const GlApi& gl, const float* data, size_t floats, int components, const std::vector<uint32_t>& indices) {
  DUSK_CHECK(!gl_, "GpuMesh::upload: already uploaded");
  gl_ = &gl;
  vao_ = createVertexArray(gl);
  vertices_ = createBuffer(gl);
  gl.NamedBufferData(vertices_.id(), static_cast<GLsizeiptr>(floats * sizeof(float)), data, GL_STATIC_DRAW);
  gl.VertexArrayVertexBuffer(vao_.id(), 0, vertices_.id(), 0, static_cast<GLsizei>(components * sizeof(float)));
  gl.VertexArrayAttribFormat(vao_.id(), 0, components, GL_FLOAT, GL_FALSE, 0);
  gl.VertexArrayAttribBinding(vao_.id(), 0, 0);
  gl.EnableVertexArrayAttrib(vao_.id(), 0);
  indices_ = createBuffer(gl);
  gl.NamedBufferData(indices_.id(), static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)), indices.data(), GL_STATIC_DRAW);
  gl.VertexArrayElementBuffer(vao_.id(), indices_.id());
  count_ = static_cast<GLsizei>(indices.size());
}

void GpuMesh::uploadInstances(const std::vector<float>& data, int vec4s_per_instance) {
  DUSK_CHECK(gl_ && !instance_buffer_, "GpuMesh::uploadInstances: upload the mesh first, once");
  const GlApi& gl = *gl_;
  instance_buffer_ = createBuffer(gl);
  gl.NamedBufferData(instance_buffer_.id(), static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  const GLsizei stride = static_cast<GLsizei>(vec4s_per_instance * 4 * sizeof(float));
  gl.VertexArrayVertexBuffer(vao_.id(), 1, instance_buffer_.id(), 0, stride);
  gl.VertexArrayBindingDivisor(vao_.id(), 1, 1);
  for (int k = 0; k < vec4s_per_instance; ++k) {
    const GLuint location = static_cast<GLuint>(1 + k);
    gl.VertexArrayAttribFormat(vao_.id(), location, 4, GL_FLOAT, GL_FALSE, static_cast<GLuint>(k * 4 * sizeof(float)));
    gl.VertexArrayAttribBinding(vao_.id(), location, 1);
    gl.EnableVertexArrayAttrib(vao_.id(), location);
  }
  instance_count_ = static_cast<GLsizei>(data.size() / static_cast<size_t>(vec4s_per_instance * 4));
}

void GpuMesh::draw() const {
  gl_->BindVertexArray(vao_.id());
  gl_->DrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
}

void GpuMesh::drawInstanced(GLsizei instances) const {
  gl_->BindVertexArray(vao_.id());
  gl_->DrawElementsInstanced(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr, instances);
}

}  // namespace dusk::gl
