// Display previews of scene-linear renders through OpenColorIO.
//
// The config is configs/ocio/config.ocio (compiled into dusk; a file can be given instead):
// scene-linear Rec.709 to the "sRGB - Display" through the view "ACES 1.0 - SDR Video" (default)
// or "Un-tone-mapped". Mid-grey 0.18 becomes 0.355954 and 0.461356 respectively, as in
// OpenColorIO's own ACES configs.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dusk/image.h"

namespace dusk::output {

inline constexpr const char* kDefaultView = "ACES 1.0 - SDR Video";

class Preview {
 public:
  // A usage Error listing the views when `view` is not one of the config's.
  explicit Preview(const std::string& view = kDefaultView, const std::optional<std::filesystem::path>& config = {});
  ~Preview();
  std::vector<std::string> views() const;
  // R, G, B (and A, kept as is) of a scene-linear image, display-encoded in 0..1.
  Image apply(const Image& scene_linear) const;
  // The same transform as GLSL 4.0 from OpenColorIO's GPU processor: a function
  // `vec4 ocioDisplay(vec4 scene_linear)`. Empty when the transform needs LUT textures or dynamic
  // uniforms (a config with LUT files): the CPU path is then the only one.
  std::string glsl() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace dusk::output
