// Terrain generators. Their heightmaps are in the format of dusk/io/heightmap.h.
//
// A heightmap asset is a one-channel float EXR, channel Y = height in metres above sea level
// (negative under water), row 0 = north (-Z), column 0 = west (-X); attributes dusk:kind =
// "heightmap" and dusk:texel_size (metres between samples). World placement (Y up, right-handed):
// sample (i, j) sits at x = (i - (w - 1) / 2) · texel, z = (j - (h - 1) / 2) · texel.
//
//  island_heightmap: fBm of periodic Perlin or value noise (styles fbm, ridged 1 - |2n - 1|,
//    billow |2n - 1|) shaped by a radial falloff to the sea: h = height · n · f(r) - depth ·
//    (1 - f(r)), f = 1 - smoothstep(radius - falloff, radius, r), r = distance from the centre /
//    half the size; then optional thermal erosion (Musgrave, Kolb, Mace, "The synthesis and
//    rendering of eroded fractal terrains", SIGGRAPH 1989): `erosion_iterations` passes moving
//    `erosion_rate` of the excess over the talus slope tan(`talus_angle`) to lower 4-neighbours,
//    computed from the previous pass (so the result does not depend on threads).
//  heightmap_file: a user's heightmap (PNG 8/16-bit, TIFF, EXR, anything OpenImageIO reads),
//    one channel (or `channel`), times `height_scale` metres (8/16-bit files are 0..1 first),
//    with `texel_size` metres; it must be non-empty and finite everywhere.
//  normal_map: tangent-space normals of a heightmap asset (see normal_map.h).
//  terrain_mesh: the heightmap as a grid mesh (see below) in Draco and glTF.
#pragma once

#include <filesystem>
#include <vector>

#include "dusk/gen/registry.h"
#include "dusk/image.h"
#include "dusk/io/heightmap.h"
#include "dusk/mesh.h"

namespace dusk::gen {

using io::Heightmap;

struct IslandParams {
  uint64_t seed = 1;
  int size = 1024;
  float texel_size = 2.0f;
  float height = 120.0f;
  float depth = 20.0f;
  std::string noise = "perlin";  // perlin | value
  std::string style = "fbm";     // fbm | ridged | billow
  int cells = 4;
  int octaves = 6;
  int lacunarity = 2;
  float gain = 0.5f;
  float radius = 0.85f;
  float falloff = 0.35f;
  int erosion_iterations = 0;
  float talus_angle = 35.0f;  // degrees
  float erosion_rate = 0.5f;
  int jobs = 1;
};
Heightmap islandHeightmap(const IslandParams& p);
// One thermal erosion pass; returns the volume moved (m · texel²).
double thermalErosionPass(Heightmap& h, float talus_slope, float rate, int jobs);

// The grid mesh of a heightmap taking every `stride`-th sample: positions as above, normals from
// central differences, UVs (0, 0) at the north-west corner to (1, 1), tangents along +X.
Mesh terrainMesh(const Heightmap& h, int stride);

Generator islandHeightmapGenerator();
Generator heightmapFileGenerator();
Generator terrainMeshGenerator();

}  // namespace dusk::gen
