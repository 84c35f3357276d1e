// The heightmap format. See heightmap.h.
#include "dusk/io/heightmap.h"

#include <fmt/format.h>

#include <algorithm>

#include "dusk/error.h"
#include "dusk/io/exr_io.h"

namespace dusk::io {

namespace fs = std::filesystem;

Image heightmapImage(const Heightmap& h) {
  Image img;
  img.width = h.width;
  img.height = h.height;
  img.channels = {"Y"};
  img.pixels = h.z;
  float lo = h.z.empty() ? 0 : h.z[0], hi = lo;
  for (float v : h.z) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  img.attributes = {{"kind", std::string("heightmap")}, {"texel_size", h.texel_size}, {"units", std::string("m")},
                    {"height_min", lo}, {"height_max", hi}};
  return img;
}

Heightmap readHeightmap(const fs::path& path) {
  Image img = readExr(path);
  auto kind = img.attributes.find("kind");
  auto texel = img.attributes.find("texel_size");
  if (kind == img.attributes.end() || std::get_if<std::string>(&kind->second) == nullptr ||
      std::get<std::string>(kind->second) != "heightmap" || texel == img.attributes.end() ||
      std::get_if<float>(&texel->second) == nullptr || img.channels != std::vector<std::string>{"Y"}) {
    throw runtimeError(fmt::format("{} is not a dusk heightmap (one Y channel, dusk:kind heightmap, dusk:texel_size)", path.string()));
  }
  Heightmap h;
  h.width = img.width;
  h.height = img.height;
  h.texel_size = std::get<float>(texel->second);
  h.z = std::move(img.pixels);
  return h;
}

}  // namespace dusk::io
