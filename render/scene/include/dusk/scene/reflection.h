// The reflection pass (report chapter 5): the sky and the terrain mirrored about the water plane
// into the water's reflection target, the terrain clipped above the plane (gl_ClipDistance). The
// mirror flips the handedness: nothing the sky or terrain draw is culled by winding. Grass is not
// reflected.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#pragma once

#include "dusk/scene/pass.h"
#include "dusk/scene/sky.h"
#include "dusk/scene/terrain.h"
#include "dusk/scene/water.h"

namespace dusk::scene {

class ReflectionPass final : public Pass {
 public:
  ReflectionPass(const gl::GlApi& gl, const WaterPass& water, const SkyPass& sky, TerrainPass& terrain)
      : gl_(gl), water_(water), sky_(sky), terrain_(terrain) {}
  const char* name() const override { return "reflection"; }
  std::string reads() const override { return "what the sky and terrain passes read"; }
  std::string writes() const override { return "the water's reflection target"; }
  void draw(const PassView& view, const gl::Framebuffer& target) override;

 private:
  const gl::GlApi& gl_;
  const WaterPass& water_;
  const SkyPass& sky_;
  TerrainPass& terrain_;
};

}  // namespace dusk::scene
