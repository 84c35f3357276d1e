// Fuzz target: a scene file through the whole config reader, as every command reads it (the YAML
// parser, the bake section with every generator's schema and checks, the render section).
#include "dusk/bake/scene.h"
#include "dusk/config.h"
#ifdef DUSK_HAVE_RENDER
#include "dusk/render/settings.h"
#endif
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return dusk::fuzz::expectErrorsOnly([&] {
    // Relative file names (heightmap_file) resolve in an empty scratch folder.
    static const std::filesystem::path dir = dusk::fuzz::scratchFile("", "empty").parent_path();
    dusk::ConfigDocument doc = dusk::loadConfigString(dusk::fuzz::bytes(data, size), "fuzz.yaml", dir);
    dusk::bake::BakeScene scene = dusk::bake::readBakeScene(doc, {"render"});
#ifdef DUSK_HAVE_RENDER
    if (dusk::ConfigMap::root(doc).has("render")) dusk::render::readRenderSettings(doc, scene);
#else
    (void)scene;
#endif
  });
}
