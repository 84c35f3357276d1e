// Terrain: island heightmaps, imported heightmaps and terrain meshes. See terrain.h. Thermal erosion:
// F. K. Musgrave, C. E. Kolb, R. S. Mace, "The synthesis and rendering of eroded fractal terrains"
// (SIGGRAPH 1989).
#include "dusk/gen/terrain.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "dusk/atomic_file.h"
#include "dusk/error.h"
#include "dusk/hash.h"
#include "dusk/io/draco_io.h"
#include "dusk/io/exr_io.h"
#include "dusk/io/gltf.h"
#include "dusk/io/heightmap.h"
#include "dusk/io/image_io.h"
#include "dusk/noise/noise.h"
#include "dusk/noise/random.h"
#include "dusk/parallel.h"

namespace dusk::gen {

namespace fs = std::filesystem;

namespace {

float smoothstep(float a, float b, float x) {
  float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

template <typename NoiseT>
void fbmRows(const IslandParams& p, Heightmap& h, bool perlin) {
  noise::FbmParams fp;
  fp.octaves = p.octaves;
  fp.lacunarity = p.lacunarity;
  fp.gain = p.gain;
  auto make = [&](int o, int scale) { return NoiseT(noise::hash(p.seed, 0x15, o), p.cells * scale, p.cells * scale); };
  noise::Fbm<NoiseT, decltype(make)> fbm(fp, make);
  const float s = static_cast<float>(p.cells) / static_cast<float>(p.size);
  const float half = 0.5f * static_cast<float>(p.size);
  parallelFor(static_cast<size_t>(p.size), p.jobs, [&](size_t yi) {
    const int y = static_cast<int>(yi);
    float* row = &h.z[yi * static_cast<size_t>(p.size)];
    fbm.row(0.5f * s, s, p.size, row, (static_cast<float>(y) + 0.5f) * s);
    for (int x = 0; x < p.size; ++x) {
      float n = perlin ? std::clamp(0.5f + 0.7f * row[x], 0.0f, 1.0f) : row[x];
      if (p.style == "ridged") n = 1.0f - std::fabs(2.0f * n - 1.0f);
      if (p.style == "billow") n = std::fabs(2.0f * n - 1.0f);
      float dx = (static_cast<float>(x) + 0.5f - half) / half, dy = (static_cast<float>(y) + 0.5f - half) / half;
      float f = 1.0f - smoothstep(p.radius - p.falloff, p.radius, std::sqrt(dx * dx + dy * dy));
      row[x] = p.height * n * f - p.depth * (1.0f - f);
    }
  });
}

}  // namespace

Heightmap islandHeightmap(const IslandParams& p) {
  Heightmap h;
  h.width = h.height = p.size;
  h.texel_size = p.texel_size;
  h.z.assign(static_cast<size_t>(p.size) * p.size, 0.0f);
  if (p.noise == "value") {
    fbmRows<noise::ValueNoise2>(p, h, false);
  } else {
    fbmRows<noise::PerlinNoise2>(p, h, true);
  }
  const float talus = std::tan(p.talus_angle * std::numbers::pi_v<float> / 180.0f) * p.texel_size;
  for (int i = 0; i < p.erosion_iterations; ++i) thermalErosionPass(h, talus, p.erosion_rate, p.jobs);
  return h;
}

double thermalErosionPass(Heightmap& h, float talus, float rate, int jobs) {
  const int w = h.width, hh = h.height;
  const Heightmap old = h;
  constexpr int kDx[4] = {1, -1, 0, 0}, kDy[4] = {0, 0, 1, -1};
  // What cell (x, y) sends to its neighbour k: rate/2 of its largest excess over the talus
  // difference, shared in proportion to each lower neighbour's excess.
  auto outflow = [&](int x, int y, int k) -> float {
    const float here = old.at(x, y);
    float excess[4] = {0, 0, 0, 0}, total = 0, largest = 0;
    for (int n = 0; n < 4; ++n) {
      const int nx = x + kDx[n], ny = y + kDy[n];
      if (nx < 0 || ny < 0 || nx >= w || ny >= hh) continue;
      const float e = here - old.at(nx, ny) - talus;
      if (e > 0) {
        excess[n] = e;
        total += e;
        largest = std::max(largest, e);
      }
    }
    return total > 0 ? 0.5f * rate * largest * excess[k] / total : 0.0f;
  };
  std::vector<double> moved(static_cast<size_t>(hh), 0.0);
  parallelFor(static_cast<size_t>(hh), jobs, [&](size_t yi) {
    const int y = static_cast<int>(yi);
    for (int x = 0; x < w; ++x) {
      float delta = 0;
      for (int k = 0; k < 4; ++k) {
        const float out = outflow(x, y, k);
        delta -= out;
        moved[yi] += out;
        const int nx = x + kDx[k], ny = y + kDy[k];
        if (nx < 0 || ny < 0 || nx >= w || ny >= hh) continue;
        delta += outflow(nx, ny, k ^ 1);  // the neighbour's flow back toward this cell
      }
      h.at(x, y) = old.at(x, y) + delta;
    }
  });
  double total = 0;
  for (double m : moved) total += m;
  return total;
}

Mesh terrainMesh(const Heightmap& h, int stride) {
  Mesh m;
  const int nx = (h.width - 1) / stride + 1, ny = (h.height - 1) / stride + 1;
  const float t = h.texel_size;
  auto height = [&](int x, int y) { return h.at(std::clamp(x, 0, h.width - 1), std::clamp(y, 0, h.height - 1)); };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int x = i * stride, y = j * stride;
      m.positions.emplace_back((static_cast<float>(x) - 0.5f * static_cast<float>(h.width - 1)) * t, height(x, y),
                               (static_cast<float>(y) - 0.5f * static_cast<float>(h.height - 1)) * t);
      const float dhdx = (height(x + 1, y) - height(x - 1, y)) / (2.0f * t);
      const float dhdz = (height(x, y + 1) - height(x, y - 1)) / (2.0f * t);
      glm::vec3 n(-dhdx, 1.0f, -dhdz);
      m.normals.push_back(n / std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z));
      m.uvs.emplace_back(nx > 1 ? static_cast<float>(i) / static_cast<float>(nx - 1) : 0.0f,
                         ny > 1 ? static_cast<float>(j) / static_cast<float>(ny - 1) : 0.0f);
      glm::vec3 tx(1.0f, dhdx, 0.0f);
      tx /= std::sqrt(tx.x * tx.x + tx.y * tx.y);
      m.tangents.emplace_back(tx, 1.0f);
    }
  }
  for (int j = 0; j + 1 < ny; ++j) {
    for (int i = 0; i + 1 < nx; ++i) {
      const uint32_t a = static_cast<uint32_t>(j * nx + i), b = a + static_cast<uint32_t>(nx), c = a + 1, d = b + 1;
      m.indices.insert(m.indices.end(), {a, b, c, c, b, d});  // counter-clockwise seen from +Y
    }
  }
  return m;
}

namespace {

const Schema<IslandParams>& islandSchema() {
  using P = IslandParams;
  static const Schema<P> schema =
      Schema<P>()
          .integer("size", &P::size, 16, 8192, "texels", "width and height")
          .number("texel_size", &P::texel_size, 0.01, 1000.0, "m", "distance between samples")
          .number("height", &P::height, 0.0, 10000.0, "m", "height of the highest possible peak above the sea")
          .number("depth", &P::depth, 0.0, 10000.0, "m", "sea floor depth outside the island")
          .choice("noise", &P::noise, {"perlin", "value"}, "base noise")
          .choice("style", &P::style, {"fbm", "ridged", "billow"}, "fbm, ridged (1 - |2n - 1|) or billow (|2n - 1|)")
          .integer("cells", &P::cells, 1, 512, "cells", "noise cells across the map at the lowest octave")
          .integer("octaves", &P::octaves, 1, 16, "", "fBm octaves")
          .integer("lacunarity", &P::lacunarity, 2, 4, "", "frequency factor per octave (an integer)")
          .number("gain", &P::gain, 0.05, 0.95, "", "amplitude factor per octave")
          .number("radius", &P::radius, 0.05, 1.5, "", "where the island meets the sea, as a fraction of half the map")
          .number("falloff", &P::falloff, 0.01, 1.5, "", "width of the coast falloff, same unit as radius")
          .integer("erosion_iterations", &P::erosion_iterations, 0, 1000, "", "thermal erosion passes (0: none)")
          .number("talus_angle", &P::talus_angle, 1.0, 89.0, "degrees", "slopes steeper than this erode")
          .number("erosion_rate", &P::erosion_rate, 0.01, 1.0, "", "fraction of the excess moved per pass")
          .seed(&P::seed);
  return schema;
}

struct HeightmapFileRecipe {
  std::string file;
  std::string channel;
  float height_scale = 100.0f;
  float texel_size = 1.0f;
};

const Schema<HeightmapFileRecipe>& heightmapFileSchema() {
  using R = HeightmapFileRecipe;
  static const Schema<R> schema = Schema<R>()
                                 .string("file", &R::file, "image file, relative to the scene file")
                                 .required()
                                 .string("channel", &R::channel, "channel to use (default: the only one, else Y, else R)")
                                 .number("height_scale", &R::height_scale, 1e-6, 1e5, "m", "metres per unit of the file's value (8/16-bit files are 0..1)")
                                 .number("texel_size", &R::texel_size, 0.001, 1000.0, "m", "distance between samples");
  return schema;
}

struct TerrainMeshRecipe {
  std::string heightmap;
  int stride = 4;
  std::string glb = "draco";
  int position_bits = 16;
};

const Schema<TerrainMeshRecipe>& terrainMeshSchema() {
  using R = TerrainMeshRecipe;
  static const Schema<R> schema = Schema<R>()
                                 .asset("heightmap", &R::heightmap, {"island_heightmap", "heightmap_file"}, "", "the heightmap asset")
                                 .required()
                                 .integer("stride", &R::stride, 1, 64, "texels", "use every stride-th sample (1: full resolution)")
                                 .choice("glb", &R::glb, {"draco", "uncompressed"}, "payload of the .glb")
                                 .integer("position_bits", &R::position_bits, 8, 30, "bits", "Draco quantization of positions");
  return schema;
}

void writeHeightmap(ArtifactSink& sink, const Heightmap& h, std::map<std::string, ImageAttribute> extra) {
  Image img = heightmapImage(h);
  for (auto& [k, v] : extra) img.attributes[k] = v;
  io::writeExrDirect(sink.file("exr"), img, io::ExrOptions{});  // float: metres need more than half's 11 bits
}

// The one channel a heightmap comes from: `wanted`, or the only one, or Y, or R.
std::optional<size_t> heightChannel(const Image& img, const std::string& wanted, std::string& why) {
  if (!wanted.empty()) {
    if (auto c = img.channelIndex(wanted)) return c;
    why = fmt::format("has no channel {} (it has {})", wanted, fmt::join(img.channels, ","));
    return std::nullopt;
  }
  if (img.channels.size() == 1) return 0;
  for (const char* c : {"Y", "R"}) {
    if (auto i = img.channelIndex(c)) return i;
  }
  why = fmt::format("has {} channels ({}); choose one with `channel`", img.channels.size(), fmt::join(img.channels, ","));
  return std::nullopt;
}

}  // namespace

Generator islandHeightmapGenerator() {
  Generator g;
  g.name = "island_heightmap";
  g.version = 1;
  g.seeded = true;
  g.summary = "A procedural island: fBm (ridged, billow) with a radial falloff to the sea and optional thermal erosion; heights in metres, float EXR.";
  g.params = islandSchema().specs();
  g.outputs = [](const Params&) { return std::vector<std::string>{"exr"}; };
  g.check = [](const ConfigMap& map, Params& p, Params&) {
    if (p["falloff"].get<double>() > p["radius"].get<double>()) {
      throw map.error("falloff", fmt::format("must not exceed radius ({})", p["radius"].get<double>()));
    }
    if (p["size"].get<int>() % p["cells"].get<int>() != 0) {
      throw map.error("cells", fmt::format("{} cells do not divide size {}", p["cells"].get<int>(), p["size"].get<int>()));
    }
  };
  g.generate = [](const Params& j, const GenerateContext& ctx, ArtifactSink& sink) {
    IslandParams p = islandSchema().decode(j);
    p.jobs = ctx.jobs;
    writeHeightmap(sink, islandHeightmap(p), {{"generator", std::string("island_heightmap")}, {"seed", std::to_string(p.seed)}});
  };
  g.exportName = [](const Params& p) { return fmt::format("island_heightmap_{}", p["size"].get<int>()); };
  return g;
}

Generator heightmapFileGenerator() {
  Generator g;
  g.name = "heightmap_file";
  g.version = 1;
  g.summary = "A user's heightmap (PNG 8/16-bit, TIFF, EXR, ...) converted to a dusk heightmap in metres.";
  g.params = heightmapFileSchema().specs();
  g.outputs = [](const Params&) { return std::vector<std::string>{"exr"}; };
  g.check = [](const ConfigMap& map, Params& p, Params& locals) {
    fs::path file = p["file"].get<std::string>();
    if (file.is_relative()) file = map.directory() / file;
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) throw map.inputError("file", fmt::format("no such file: {}", file.string()));
    Image img;
    try {
      img = io::readImage(file);
    } catch (const Error& e) {
      throw map.inputError("file", e.what());
    }
    if (img.width == 0 || img.height == 0 || img.pixels.empty()) throw map.inputError("file", fmt::format("{} is empty", file.string()));
    std::string why;
    auto c = heightChannel(img, p["channel"].get<std::string>(), why);
    if (!c) throw map.has("channel") ? map.inputError("channel", fmt::format("{} {}", file.string(), why)) : map.inputError("file", fmt::format("{} {}", file.string(), why));
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width; ++x) {
        if (!std::isfinite(img.at(x, y, *c))) {
          throw map.inputError("file", fmt::format("{} has a non-finite height (NaN or Inf) at ({}, {})", file.string(), x, y));
        }
      }
    }
    p["file_xxh3"] = hashFile(file).hex();  // the content is the recipe; the path is only where to read it
    locals["file"] = fs::absolute(file).string();
  };
  g.generate = [](const Params& j, const GenerateContext& ctx, ArtifactSink& sink) {
    const HeightmapFileRecipe r = heightmapFileSchema().decode(j);
    Image img = io::readImage(ctx.locals.at("file").get<std::string>());
    std::string why;
    size_t c = *heightChannel(img, r.channel, why);
    Heightmap h;
    h.width = img.width;
    h.height = img.height;
    h.texel_size = r.texel_size;
    const float scale = r.height_scale;
    h.z.resize(static_cast<size_t>(h.width) * h.height);
    for (int y = 0; y < h.height; ++y) {
      for (int x = 0; x < h.width; ++x) h.at(x, y) = scale * img.at(x, y, c);
    }
    writeHeightmap(sink, h, {{"generator", std::string("heightmap_file")}, {"source_xxh3", j["file_xxh3"].get<std::string>()}});
  };
  g.exportName = [](const Params&) { return std::string("heightmap"); };
  return g;
}

Generator terrainMeshGenerator() {
  Generator g;
  g.name = "terrain_mesh";
  g.version = 1;
  g.summary = "A heightmap asset as a grid mesh (positions in metres, normals, UVs, tangents), Draco .drc and glTF .glb.";
  g.params = terrainMeshSchema().specs();
  g.outputs = [](const Params&) { return std::vector<std::string>{"drc", "glb"}; };
  g.generate = [](const Params& j, const GenerateContext& ctx, ArtifactSink& sink) {
    const TerrainMeshRecipe r = terrainMeshSchema().decode(j);
    Heightmap h = io::readHeightmap(ctx.inputs.at("heightmap"));
    const int stride = r.stride;
    if (stride >= h.width || stride >= h.height) {
      throw runtimeError(fmt::format("stride {} leaves less than two samples of a {}x{} heightmap", stride, h.width, h.height));
    }
    Mesh mesh = terrainMesh(h, stride);
    io::DracoOptions draco;
    draco.position_bits = r.position_bits;
    writeFile(sink.file("drc"), io::encodeDraco(mesh, draco).bytes);
    io::GlbOptions glb;
    glb.draco = r.glb == "draco";
    glb.draco_options = draco;
    glb.name = "terrain";
    writeFile(sink.file("glb"), io::encodeGlb(mesh, glb));
  };
  g.exportName = [](const Params& p) { return fmt::format("terrain_s{}", p["stride"].get<int>()); };
  return g;
}

}  // namespace dusk::gen
