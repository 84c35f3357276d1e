// The motion-vector pass: screen-space motion of the camera (pixels to the next and from the
// previous frame, y up), from the frame's pinhole sample's depth and the camera path at the
// frames around it. Sample 0 only (the pinhole at the frame's time); its own RGBA32F target holds
// forward u, v and backward u, v. Grass sway, water and clouds are not in it.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "dusk/gl/context.h"
#include "dusk/gl/fullscreen.h"
#include "dusk/gl/shader.h"
#include "dusk/scene/pass.h"
#include "dusk/sequence/animation.h"

namespace dusk::scene {

class MotionPass final : public Pass {
 public:
  MotionPass(const gl::GlContext& context, const sequence::CameraPath& camera, int width, int height,
             const std::optional<std::filesystem::path>& shader_dir);
  const char* name() const override { return "motion"; }
  std::string reads() const override { return "the target's depth; the camera path"; }
  std::string writes() const override { return "its motion-vector target"; }
  bool drawsSample(int sample) const override { return sample == 0; }
  void draw(const PassView& view, const gl::Framebuffer& target) override;
  // Forward u, v, backward u, v per pixel, row 0 at the top.
  std::vector<float> read() const { return target_.readColor(); }

 private:
  const sequence::CameraPath& camera_;
  double aspect_;
  gl::Program program_;
  gl::Framebuffer target_;
  gl::FullScreen full_screen_;
};

}  // namespace dusk::scene
