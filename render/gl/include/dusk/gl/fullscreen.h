// Full-screen passes: one triangle covering the viewport, made by shaders/fullscreen.vert from
// gl_VertexID alone (no buffers; GL core still wants a vertex array bound, this owns it).
#pragma once

#include "dusk/gl/gl_api.h"
#include "dusk/gl/object.h"
#include "dusk/gl/shader.h"

namespace dusk::gl {

class FullScreen {
 public:
  explicit FullScreen(const GlApi& gl) : gl_(gl), vao_(createVertexArray(gl)) {}
  // `program` over the bound target reading `texture` at unit 0, with depth testing and depth
  // writes off.
  void draw(const Program& program, GLuint texture) const {
    gl_.Disable(GL_DEPTH_TEST);
    gl_.DepthMask(GL_FALSE);
    gl_.UseProgram(program.id());
    gl_.BindTextureUnit(0, texture);
    drawTriangle();
  }
  // Only the triangle: the caller has set the program, textures and state.
  void drawTriangle() const {
    gl_.BindVertexArray(vao_.id());
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
  }

 private:
  const GlApi& gl_;
  VertexArray vao_;
};

}  // namespace dusk::gl
