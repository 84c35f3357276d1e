// The heightmap format dusk's terrain assets share: a one-channel float EXR, channel Y = height in
// metres above sea level (negative under water), row 0 = north (-Z), column 0 = west (-X),
// attributes dusk:kind = "heightmap" and dusk:texel_size (metres between samples). World
// placement (Y up, right-handed): sample (i, j) sits at x = (i - (w - 1) / 2) · texel,
// z = (j - (h - 1) / 2) · texel.
#pragma once

#include <filesystem>
#include <vector>

#include "dusk/image.h"

namespace dusk::io {

struct Heightmap {
  int width = 0;
  int height = 0;
  float texel_size = 1.0f;
  std::vector<float> z;  // metres, row-major
  float at(int x, int y) const { return z[static_cast<size_t>(y) * width + x]; }
  float& at(int x, int y) { return z[static_cast<size_t>(y) * width + x]; }
};

Image heightmapImage(const Heightmap& h);
// Reads a heightmap asset; a runtime Error naming the file when it is not one.
Heightmap readHeightmap(const std::filesystem::path& path);

}  // namespace dusk::io
