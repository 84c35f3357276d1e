// The reflection pass. See reflection.h.
#include "dusk/scene/reflection.h"

namespace dusk::scene {

void ReflectionPass::draw(const PassView& view, const gl::Framebuffer&) {
  water_.reflection().bind();
  const glm::dmat4 mirrored = mirroredView(view.view, water_.level());
  sky_.drawWith(mirrored, view.projection, view);
  gl_.Enable(GL_CLIP_DISTANCE0);
  terrain_.drawWith(glm::mat4(view.projection * mirrored), glm::vec4(0.0f, 1.0f, 0.0f, -static_cast<float>(water_.level())), view);
  gl_.Disable(GL_CLIP_DISTANCE0);
}

}  // namespace dusk::scene
