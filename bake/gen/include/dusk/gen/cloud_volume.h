// cloud_volume — tileable 3D cloud noise, two methods:
//
//  report (the report's chapter 5): layers of periodic value noise with linear interpolation,
//    each layer with half the resolution and half the lattice cells of the one above it, combined
//    two at a time from the coarsest (the coarser layer resampled trilinearly to the finer one's
//    resolution, weighted 1 against `gain` for the finer), box-blurred by `blur` texels after each
//    combination, then the exponential filter d = 1 - sharpness^(255 · max(v - cover, 0)). One
//    channel Y, density in [0, 1], size³ texels, tileable in x, y and z.
//  nubis (after Schneider, "The real-time volumetric cloudscapes of Horizon Zero Dawn", SIGGRAPH
//    2015 course): a shape volume shape_size³ RGBA — R = Perlin-Worley (Perlin fBm dilated by
//    inverted-Worley fBm), G, B, A = inverted-Worley fBm at 2, 4 and 8 times the base cells; a
//    detail volume detail_size³ RGB of inverted-Worley fBm at 1, 2 and 4 times its cells; and a
//    curl_size² 2D curl-noise map RG = (∂ψ/∂y, -∂ψ/∂x) / max |∇ψ| of a Perlin fBm potential ψ.
//    All values in [0, 1] except the curl map's [-1, 1]; everything tiles.
// Volumes are multi-part EXRs, one part per z slice ("slice_000", ...), each with the attributes
// dusk:volume_size ("X Y Z") and dusk:channels (what each channel holds); with `atlas` also a 2D
// flipbook: slices in a grid of `cols` = the smallest power of two >= sqrt(z) columns, slice z at
// column z % cols, row z / cols (dusk:atlas_grid "cols rows"). Coordinates: x right, y down the
// image rows, z the slice index; texel centres sample the noise at (i + 0.5) · cells / size.
// Half floats by default (precision: float for 32-bit); never 8-bit.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#pragma once

#include <string>
#include <vector>

#include "dusk/gen/registry.h"
#include "dusk/image.h"

namespace dusk::gen {

struct Volume {
  int nx = 0, ny = 0, nz = 0;
  std::vector<std::string> channels;
  std::vector<float> data;  // channels interleaved, x fastest, then y, then z
  float& at(int x, int y, int z, size_t c) {
    return data[((static_cast<size_t>(z) * ny + y) * nx + x) * channels.size() + c];
  }
  float at(int x, int y, int z, size_t c) const {
    return data[((static_cast<size_t>(z) * ny + y) * nx + x) * channels.size() + c];
  }
};

struct ReportCloudParams {
  uint64_t seed = 1;
  int size = 64;
  int cells = 8;    // lattice cells of the finest layer along each axis
  int layers = 4;   // the coarsest has cells / 2^(layers-1) cells
  float gain = 0.5f;
  int blur = 2;     // box blur radius in texels after each combination, 0: none
  float cover = 0.4f;
  float sharpness = 0.97f;
  int jobs = 1;
};
Volume reportClouds(const ReportCloudParams& p);

struct NubisParams {
  uint64_t seed = 1;
  int shape_size = 128;
  int shape_cells = 4;
  int detail_size = 32;
  int detail_cells = 4;
  int curl_size = 128;
  int curl_cells = 4;
  int jobs = 1;
};
Volume nubisShape(const NubisParams& p);
Volume nubisDetail(const NubisParams& p);
Image curlNoise(const NubisParams& p);

// The flipbook atlas of a volume (see above).
Image volumeAtlas(const Volume& v);

Generator cloudVolumeGenerator();

}  // namespace dusk::gen
