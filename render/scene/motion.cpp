// The motion-vector pass. See motion.h; the arithmetic is shaders/motion.frag.
#include "dusk/scene/motion.h"

namespace dusk::scene {

MotionPass::MotionPass(const gl::GlContext& context, const sequence::CameraPath& camera, int width, int height,
                       const std::optional<std::filesystem::path>& shader_dir)
    : camera_(camera),
      aspect_(static_cast<double>(width) / height),
      program_(context, "fullscreen.vert", "motion.frag", shader_dir),
      target_(context, width, height, GL_RGBA32F, false),
      full_screen_(context.gl()) {
  program_.set("depth_texture", unit::kImage).set("viewport", glm::vec2(static_cast<float>(width), static_cast<float>(height)));
}

void MotionPass::draw(const PassView& view, const gl::Framebuffer& target) {
  auto viewProjectionAt = [&](double frame) {
    const sequence::CameraPose c = camera_.at(frame);
    return glm::mat4(sequence::projectionMatrix(c, aspect_) * sequence::viewMatrix(c));
  };
  const sequence::CameraPose pose = camera_.at(view.frame);
  program_.set("inverse_view_projection", glm::inverse(viewProjectionAt(view.frame)))
      .set("next_view_projection", viewProjectionAt(view.frame + 1.0))
      .set("previous_view_projection", viewProjectionAt(view.frame - 1.0))
      .set("camera_position", glm::vec3(pose.position));
  target_.bind();
  full_screen_.draw(program_, target.depthTexture());
}

}  // namespace dusk::scene
