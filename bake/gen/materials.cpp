// Terrain material layers, grass blades and water normals. See materials.h.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#include "dusk/gen/materials.h"

#include <fmt/format.h>

#include <cmath>

#include "dusk/hash.h"
#include "dusk/io/exr_io.h"
#include "dusk/noise/noise.h"
#include "dusk/noise/random.h"
#include "dusk/parallel.h"

namespace dusk::gen {

namespace {

using noise::Fbm;
using noise::FbmParams;

// Signed xyz normals (OpenGL: y north = up in the image) of a periodic height field.
void normalsOf(const std::vector<float>& h, int n, float strength, float* out, size_t stride) {
  auto at = [&](int x, int y) { return h[static_cast<size_t>((y + n) % n) * n + static_cast<size_t>((x + n) % n)]; };
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const float gx = 0.5f * strength * (at(x + 1, y) - at(x - 1, y));
      const float grow = 0.5f * strength * (at(x, y + 1) - at(x, y - 1));
      const float nx = -gx, ny = grow, len = std::sqrt(nx * nx + ny * ny + 1.0f);
      float* px = out + (static_cast<size_t>(y) * n + x) * stride;
      px[0] = nx / len;
      px[1] = ny / len;
      px[2] = 1.0f / len;
    }
  }
}

template <typename NoiseT>
std::vector<float> fbmField(uint64_t seed, int n, int cells, int octaves, int jobs, bool perlin) {
  FbmParams fp;
  fp.octaves = octaves;
  auto make = [&](int o, int scale) { return NoiseT(noise::hash(seed, o), cells * scale, cells * scale); };
  Fbm<NoiseT, decltype(make)> fbm(fp, make);
  std::vector<float> h(static_cast<size_t>(n) * n);
  const float s = static_cast<float>(cells) / static_cast<float>(n);
  parallelFor(static_cast<size_t>(n), jobs, [&](size_t y) {
    float* row = &h[y * static_cast<size_t>(n)];
    fbm.row(0.5f * s, s, n, row, (static_cast<float>(y) + 0.5f) * s);
    if (perlin) {
      for (int x = 0; x < n; ++x) row[x] = std::clamp(0.5f + 0.7f * row[x], 0.0f, 1.0f);
    }
  });
  return h;
}

// The layer's height field in 0..1 (see materials.h for what each layer uses).
std::vector<float> layerHeight(const std::string& name, int n, uint64_t seed, int jobs) {
  const uint64_t s = noise::hash(seed, static_cast<int64_t>(hashBytes(name).low & 0xffff));  // not std::hash: it is not portable
  if (name == "sand") {
    std::vector<float> h = fbmField<noise::ValueNoise2>(s, n, 16, 4, jobs, false);
    // Wind ripples: a periodic sine across the tile, bent by the noise.
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        float& v = h[static_cast<size_t>(y) * n + x];
        const float phase = 2.0f * 3.14159265f * (12.0f * static_cast<float>(y) / static_cast<float>(n) + 1.5f * v);
        v = 0.6f * v + 0.4f * (0.5f + 0.5f * std::sin(phase));
      }
    }
    return h;
  }
  if (name == "grass") return fbmField<noise::PerlinNoise2>(s, n, 8, 5, jobs, true);
  if (name == "rock") {
    std::vector<float> h = fbmField<noise::PerlinNoise2>(s, n, 4, 5, jobs, true);
    noise::WorleyNoise2 cracks(noise::hash(s, 7), 6, 6);
    const float k = 6.0f / static_cast<float>(n);
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        noise::WorleyResult w = cracks((x + 0.5f) * k, (y + 0.5f) * k);
        float& v = h[static_cast<size_t>(y) * n + x];
        v = 0.55f * v + 0.45f * std::clamp((w.f2 - w.f1) * 3.0f, 0.0f, 1.0f);
      }
    }
    return h;
  }
  return fbmField<noise::ValueNoise2>(s, n, 4, 3, jobs, false);  // snow
}

const std::vector<MaterialLayer>& defaultLayers() {
  // Colours: linear Rec.709 albedos of dry sand, grass, grey rock and snow; specular as the
  // report's (intensity, shininess) pairs.
  static const std::vector<MaterialLayer> kLayers = {
      {"sand", {0.55f, 0.45f, 0.30f}, 0.25f, 2.0f, 0.05f, 4.0f},
      {"grass", {0.10f, 0.22f, 0.05f}, 0.45f, 3.0f, 0.08f, 8.0f},
      {"rock", {0.30f, 0.28f, 0.26f}, 0.50f, 6.0f, 0.15f, 16.0f},
      {"snow", {0.85f, 0.87f, 0.90f}, 0.08f, 1.5f, 0.45f, 32.0f},
  };
  return kLayers;
}

struct MaterialsRecipe {
  int size = 512;
  std::vector<MaterialLayer> layers = defaultLayers();
};

const Schema<MaterialsRecipe>& materialsSchema() {
  static const Schema<MaterialsRecipe> schema = [] {
    Schema<MaterialsRecipe> s;
    s.integer("size", &MaterialsRecipe::size, 64, 4096, "texels", "width and height of every layer");
    for (size_t i = 0; i < defaultLayers().size(); ++i) {
      const std::string& name = defaultLayers()[i].name;
      s.numbers(name + "_color", [i](auto& r) -> auto& { return r.layers[i].color; }, 0.0, 1.0, "", name + " albedo, linear Rec.709")
          .number(name + "_variation", [i](auto& r) -> auto& { return r.layers[i].variation; }, 0.0, 2.0, "", name + " albedo variation with the height field")
          .number(name + "_bump", [i](auto& r) -> auto& { return r.layers[i].bump; }, 0.0, 100.0, "", name + " normal strength (height units per texel)")
          .number(name + "_specular", [i](auto& r) -> auto& { return r.layers[i].specular; }, 0.0, 1.0, "", name + " specular intensity")
          .number(name + "_shininess", [i](auto& r) -> auto& { return r.layers[i].shininess; }, 1.0, 512.0, "", name + " specular exponent");
    }
    return s;
  }();
  return schema;
}

const Schema<GrassParams>& grassSchema() {
  using P = GrassParams;
  static const Schema<P> schema = Schema<P>()
                                 .integer("width", &P::width, 16, 8192, "texels", "texture width (all variants)")
                                 .integer("height", &P::height, 16, 8192, "texels", "texture height")
                                 .integer("variants", &P::variants, 1, 16, "", "tuft variants, side by side")
                                 .integer("blades", &P::blades, 1, 256, "", "blades per variant")
                                 .numbers("base_color", &P::base_color, 0.0, 1.0, "", "colour at the root, linear Rec.709")
                                 .numbers("tip_color", &P::tip_color, 0.0, 1.0, "", "colour at the tip")
                                 .seed(&P::seed);
  return schema;
}

const Schema<WaterParams>& waterSchema() {
  using P = WaterParams;
  static const Schema<P> schema = Schema<P>()
                                 .integer("size", &P::size, 16, 2048, "texels", "width and height of a frame")
                                 .integer("frames", &P::frames, 2, 512, "", "time slices of one loop")
                                 .integer("cells", &P::cells, 1, 64, "cells", "Perlin cells across a frame (divides size)")
                                 .integer("time_cells", &P::time_cells, 1, 64, "cells", "Perlin cells along one loop of time")
                                 .integer("octaves", &P::octaves, 1, 8, "", "fBm octaves")
                                 .number("strength", &P::strength, 0.0, 100.0, "", "normal strength (noise units per texel, times size / cells)")
                                 .seed(&P::seed);
  return schema;
}

}  // namespace

Image materialLayer(const MaterialLayer& layer, int size, uint64_t seed, int jobs) {
  std::vector<float> h = layerHeight(layer.name, size, seed, jobs);
  Image img;
  img.width = img.height = size;
  img.channels = {"albedo.R", "albedo.G", "albedo.B", "normal.X", "normal.Y", "normal.Z"};
  img.pixels.resize(img.pixelCount() * 6);
  for (size_t i = 0; i < h.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      img.pixels[i * 6 + c] = std::clamp(layer.color[c] * (1.0f + layer.variation * (h[i] - 0.5f)), 0.0f, 1.0f);
    }
  }
  normalsOf(h, size, layer.bump, img.pixels.data() + 3, 6);
  return img;
}

Image grassBlades(const GrassParams& p) {
  Image img;
  img.width = p.width;
  img.height = p.height;
  img.channels = {"R", "G", "B", "A"};
  std::vector<float> premul(img.pixelCount() * 4, 0.0f);
  noise::Rng rng(noise::hash(p.seed, 0x96a55));
  const float column = static_cast<float>(p.width) / static_cast<float>(p.variants);
  for (int v = 0; v < p.variants; ++v) {
    for (int b = 0; b < p.blades; ++b) {
      const float x0 = column * (static_cast<float>(v) + 0.15f + 0.7f * rng.uniform());
      const float blade_h = static_cast<float>(p.height) * (0.55f + 0.43f * rng.uniform());
      const float lean = column * 0.35f * (2.0f * rng.uniform() - 1.0f);
      const float half_w = std::max(1.0f, column * (0.02f + 0.03f * rng.uniform()));
      const float shade = 0.75f + 0.5f * rng.uniform();
      for (int y = 0; y < p.height; ++y) {
        const float t = (static_cast<float>(p.height) - (static_cast<float>(y) + 0.5f)) / blade_h;  // 0 at the bottom, 1 at the tip
        if (t < 0.0f || t > 1.0f) continue;
        const float cx = x0 + lean * t * t, w = half_w * (1.0f - t);
        const int xa = std::max(0, static_cast<int>(std::floor(cx - w - 1))), xb = std::min(p.width - 1, static_cast<int>(std::ceil(cx + w + 1)));
        for (int x = xa; x <= xb; ++x) {
          const float cover = std::clamp(w + 0.5f - std::fabs(static_cast<float>(x) + 0.5f - cx), 0.0f, 1.0f);
          if (cover <= 0) continue;
          float* px = &premul[(static_cast<size_t>(y) * p.width + x) * 4];
          for (int c = 0; c < 3; ++c) {
            const float col = std::clamp(shade * (p.base_color[c] + (p.tip_color[c] - p.base_color[c]) * t), 0.0f, 1.0f);
            px[c] = col * cover + px[c] * (1.0f - cover);  // "over", premultiplied
          }
          px[3] = cover + px[3] * (1.0f - cover);
        }
      }
    }
  }
  img.pixels = std::move(premul);  // associated alpha, as OpenEXR defines RGBA
  return img;
}

std::vector<Image> waterNormals(const WaterParams& p) {
  FbmParams fp;
  fp.octaves = p.octaves;
  auto make = [&](int o, int scale) { return noise::PerlinNoise3(noise::hash(p.seed, 0x3a7e, o), p.cells * scale, p.cells * scale, p.time_cells * scale); };
  Fbm<noise::PerlinNoise3, decltype(make)> fbm(fp, make);
  std::vector<Image> frames(static_cast<size_t>(p.frames));
  const float s = static_cast<float>(p.cells) / static_cast<float>(p.size);
  parallelFor(frames.size(), p.jobs, [&](size_t t) {
    const float z = (static_cast<float>(t) + 0.5f) * static_cast<float>(p.time_cells) / static_cast<float>(p.frames);
    std::vector<float> h(static_cast<size_t>(p.size) * p.size);
    for (int y = 0; y < p.size; ++y) fbm.row(0.5f * s, s, p.size, &h[static_cast<size_t>(y) * p.size], (static_cast<float>(y) + 0.5f) * s, z);
    Image& img = frames[t];
    img.width = img.height = p.size;
    img.channels = {"R", "G", "B"};
    img.pixels.resize(img.pixelCount() * 3);
    normalsOf(h, p.size, p.strength, img.pixels.data(), 3);
  });
  return frames;
}

Generator terrainMaterialsGenerator() {
  Generator g;
  g.name = "terrain_materials";
  g.version = 1;
  g.seeded = true;
  g.summary = "Tileable sand, grass, rock and snow layers (albedo and normals) as one multi-part EXR with each layer's specular intensity and shininess.";
  g.params = materialsSchema().specs();
  g.outputs = [](const Params&) { return std::vector<std::string>{"exr"}; };
  g.generate = [](const Params& j, const GenerateContext& ctx, ArtifactSink& sink) {
    const MaterialsRecipe r = materialsSchema().decode(j);
    std::vector<io::ExrPart> parts;
    for (const MaterialLayer& l : r.layers) {
      Image img = materialLayer(l, r.size, j["seed"].get<uint64_t>(), ctx.jobs);
      img.attributes = {{"generator", std::string("terrain_materials")}, {"layer", l.name},
                        {"specular_intensity", l.specular}, {"shininess", l.shininess},
                        {"color_space", std::string("linear Rec.709")}, {"normal_convention", std::string("opengl, signed xyz")}};
      parts.push_back({l.name, std::move(img)});
    }
    io::ExrOptions half;
    half.half = true;
    io::writeExrPartsDirect(sink.file("exr"), parts, half);
  };
  g.exportName = [](const Params& p) { return fmt::format("terrain_materials_{}", p["size"].get<int>()); };
  return g;
}

Generator grassBladesGenerator() {
  Generator g;
  g.name = "grass_blades";
  g.version = 1;
  g.seeded = true;
  g.summary = "Grass blade texture: variants side by side, tapered curved blades with anti-aliased alpha, RGBA half EXR (premultiplied, as OpenEXR defines).";
  g.params = grassSchema().specs();
  g.outputs = [](const Params&) { return std::vector<std::string>{"exr"}; };
  g.check = [](const ConfigMap& map, Params& p, Params&) {
    if (p["width"].get<int>() < 8 * p["variants"].get<int>()) {
      throw map.error("variants", fmt::format("{} variants need a width of at least {}", p["variants"].get<int>(), 8 * p["variants"].get<int>()));
    }
  };
  g.generate = [](const Params& j, const GenerateContext&, ArtifactSink& sink) {
    const GrassParams p = grassSchema().decode(j);
    Image img = grassBlades(p);
    img.attributes = {{"generator", std::string("grass_blades")}, {"variants", p.variants}, {"alpha", std::string("premultiplied; discard below 0.5")},
                      {"color_space", std::string("linear Rec.709")}};
    io::ExrOptions half;
    half.half = true;
    io::writeExrDirect(sink.file("exr"), img, half);
  };
  g.exportName = [](const Params& p) { return fmt::format("grass_blades_{}", p["variants"].get<int>()); };
  return g;
}

Generator waterNormalsGenerator() {
  Generator g;
  g.name = "water_normals";
  g.version = 1;
  g.seeded = true;
  g.summary = "Animated tileable water normals: a volume whose z is time, tileable in x, y and time, one EXR part per frame.";
  g.params = waterSchema().specs();
  g.outputs = [](const Params&) { return std::vector<std::string>{"exr"}; };
  g.check = [](const ConfigMap& map, Params& p, Params&) {
    if (p["size"].get<int>() % p["cells"].get<int>() != 0) {
      throw map.error("cells", fmt::format("{} cells do not divide size {}", p["cells"].get<int>(), p["size"].get<int>()));
    }
  };
  g.generate = [](const Params& j, const GenerateContext& ctx, ArtifactSink& sink) {
    WaterParams p = waterSchema().decode(j);
    // Strength per texel in noise units: scale by texels per cell so it does not depend on size.
    p.strength = p.strength * static_cast<float>(p.size) / static_cast<float>(p.cells);
    p.jobs = ctx.jobs;
    std::vector<Image> frames = waterNormals(p);
    std::vector<io::ExrPart> parts;
    for (size_t t = 0; t < frames.size(); ++t) {
      frames[t].attributes = {{"generator", std::string("water_normals")}, {"frame", static_cast<int>(t)},
                              {"volume_size", fmt::format("{} {} {}", p.size, p.size, p.frames)},
                              {"channels", std::string("R, G, B: tangent-space normal xyz (opengl), signed")},
                              {"time", std::string("z = frame; loops: frame N equals frame 0")}};
      parts.push_back({fmt::format("frame_{:03d}", t), std::move(frames[t])});
    }
    io::ExrOptions half;
    half.half = true;
    io::writeExrPartsDirect(sink.file("exr"), parts, half);
  };
  g.exportName = [](const Params& p) { return fmt::format("water_normals_{}", p["size"].get<int>()); };
  return g;
}

}  // namespace dusk::gen
