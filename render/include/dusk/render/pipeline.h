// The render pipeline as one call, as pbrt's RenderCPU: the assets a scene's render section needs
// baked into the store (cached ones only checked), a headless GL context, the frames rendered in
// order and written by the frame writer. `dusk render` is argument handling around it; a farm's
// workers call it for their frames.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dusk/bake/scene.h"
#include "dusk/config.h"
#include "dusk/gl/context.h"
#include "dusk/gl/pass_clock.h"
#include "dusk/progress.h"
#include "dusk/render/renderer.h"
#include "dusk/render/settings.h"
#include "dusk/store/store.h"

namespace dusk::render {

struct RenderJob {
  const ConfigDocument* doc = nullptr;     // the scene file (its bytes are hashed into every frame)
  const bake::BakeScene* scene = nullptr;  // its bake section
  const RenderSettings* settings = nullptr;
  std::vector<long> frames;  // in order, each within the sequence
  int samples = 1;           // renders per frame
  bool resume = false;       // skip frames whose outputs exist and read completely
  gl::GlBackend backend = gl::GlBackend::kOsmesa;
  std::optional<std::filesystem::path> shader_dir;
  std::filesystem::path cache;  // the asset store
  int jobs = 1;                 // bake threads
};

struct RenderReport {
  size_t rendered = 0, skipped = 0;
  double render_seconds = 0;    // the frames' render times summed
  double sequence_seconds = 0;  // from the first render to the last file written
  gl::FrameTiming timing;       // summed over the rendered frames
  std::string gl_renderer;      // the context's GL_RENDERER
};

// The asset names the settings draw (the bake order bakes their inputs too).
std::vector<std::string> renderAssets(const RenderSettings& settings);

// Whether the context can make the frame's targets: each side within the GL's
// GL_MAX_TEXTURE_SIZE, and on a software renderer (llvmpipe: its targets live in memory) each
// target under Mesa's 2 GiB a texture and their estimated memory within the memory available; a
// runtime Error that says what fits otherwise.
void checkFrameFits(const gl::GlContext& context, const RenderSettings& settings);

// Renders job.frames, reporting each frame (and each sample) to `progress`.
RenderReport renderSequence(const RenderJob& job, Progress& progress);

}  // namespace dusk::render
