// Tileable cloud noise volumes. See cloud_volume.h. Nubis: A. Schneider, "The real-time volumetric
// cloudscapes of Horizon Zero Dawn" (SIGGRAPH 2015, Advances in Real-Time Rendering); curl noise:
// R. Bridson et al., "Curl-Noise for Procedural Fluid Flow" (SIGGRAPH 2007).
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#include "dusk/gen/cloud_volume.h"

#include <fmt/format.h>

#include <cmath>

#include "dusk/io/exr_io.h"
#include "dusk/noise/noise.h"
#include "dusk/noise/random.h"
#include "dusk/parallel.h"

namespace dusk::gen {

namespace {

using noise::Fbm;
using noise::FbmParams;

Volume makeVolume(int n, std::vector<std::string> channels) {
  Volume v;
  v.nx = v.ny = v.nz = n;
  v.channels = std::move(channels);
  v.data.assign(static_cast<size_t>(n) * n * n * v.channels.size(), 0.0f);
  return v;
}

int wrap(int i, int n) { return ((i % n) + n) % n; }

// Trilinear resampling of a periodic single-channel volume to n³ (texel centres aligned).
Volume resample(const Volume& src, int n) {
  Volume out = makeVolume(n, src.channels);
  const float s = static_cast<float>(src.nx) / static_cast<float>(n);
  for (int z = 0; z < n; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        float fx = (x + 0.5f) * s - 0.5f, fy = (y + 0.5f) * s - 0.5f, fz = (z + 0.5f) * s - 0.5f;
        int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy)), z0 = static_cast<int>(std::floor(fz));
        float tx = fx - x0, ty = fy - y0, tz = fz - z0;
        float v = 0;
        for (int dz = 0; dz < 2; ++dz) {
          for (int dy = 0; dy < 2; ++dy) {
            for (int dx = 0; dx < 2; ++dx) {
              float w = (dx ? tx : 1 - tx) * (dy ? ty : 1 - ty) * (dz ? tz : 1 - tz);
              v += w * src.at(wrap(x0 + dx, src.nx), wrap(y0 + dy, src.ny), wrap(z0 + dz, src.nz), 0);
            }
          }
        }
        out.at(x, y, z, 0) = v;
      }
    }
  }
  return out;
}

// Separable box blur with wrap-around, radius r, along x, y and z.
void boxBlur(Volume& v, int r) {
  if (r <= 0) return;
  const int n = v.nx;
  std::vector<float> line(n);
  const float k = 1.0f / static_cast<float>(2 * r + 1);
  for (int axis = 0; axis < 3; ++axis) {
    for (int a = 0; a < n; ++a) {
      for (int b = 0; b < n; ++b) {
        auto ref = [&](int i) -> float& {
          return axis == 0 ? v.at(i, a, b, 0) : axis == 1 ? v.at(a, i, b, 0) : v.at(a, b, i, 0);
        };
        for (int i = 0; i < n; ++i) {
          float s = 0;
          for (int d = -r; d <= r; ++d) s += ref(wrap(i + d, n));
          line[i] = s * k;
        }
        for (int i = 0; i < n; ++i) ref(i) = line[i];
      }
    }
  }
}

Volume valueLayer(uint64_t seed, int n, int cells, int jobs) {
  Volume v = makeVolume(n, {"Y"});
  noise::ValueNoise3 noise(seed, cells, cells, cells, noise::Interp::kLinear);
  const float s = static_cast<float>(cells) / static_cast<float>(n);
  parallelFor(static_cast<size_t>(n), jobs, [&](size_t zi) {
    int z = static_cast<int>(zi);
    for (int y = 0; y < n; ++y) noise.addRow(0.5f * s, s, (y + 0.5f) * s, (z + 0.5f) * s, n, &v.at(0, y, z, 0), 1.0f);
  });
  return v;
}

// The report's recursive composition: layer k has size >> k texels and cells >> k cells.
Volume composeLayers(const ReportCloudParams& p, int k) {
  Volume layer = valueLayer(noise::hash(p.seed, 0xc10d, k), p.size >> k, p.cells >> k, p.jobs);
  if (k + 1 < p.layers) {
    Volume coarse = resample(composeLayers(p, k + 1), layer.nx);
    for (size_t i = 0; i < layer.data.size(); ++i) layer.data[i] = (coarse.data[i] + p.gain * layer.data[i]) / (1.0f + p.gain);
    boxBlur(layer, p.blur);
  }
  return layer;
}

// Inverted-Worley fBm, 3 octaves (weights 0.625, 0.25, 0.125 as in Schneider's course),
// evaluated a row of texels at a time.
struct WorleyFbm {
  std::vector<noise::WorleyNoise3> octaves;
  WorleyFbm(uint64_t seed, int cells) {
    for (int o = 0; o < 3; ++o) octaves.emplace_back(noise::hash(seed, o), cells << o, cells << o, cells << o);
  }
  // out[i] for the points (x0 + i step, y, z), i < count.
  void row(float x0, float step, float y, float z, int count, float* out, std::vector<float>& tmp) const {
    const float w[3] = {0.625f, 0.25f, 0.125f};
    tmp.resize(static_cast<size_t>(count));
    std::fill(out, out + count, 0.0f);
    for (int o = 0; o < 3; ++o) {
      const float k = static_cast<float>(1 << o);
      octaves[o].f1Row(x0 * k, step * k, y * k, z * k, count, tmp.data());
      for (int i = 0; i < count; ++i) out[i] += w[o] * std::clamp(1.0f - tmp[i], 0.0f, 1.0f);
    }
  }
};

// Calls f(z, y, row_coords) for every row of an n³ volume sampled over `cells` lattice cells.
template <typename F>
void forRows(int n, int cells, int jobs, F f) {
  const float s = static_cast<float>(cells) / static_cast<float>(n);
  parallelFor(static_cast<size_t>(n), jobs, [&](size_t zi) {
    std::vector<float> scratch;
    for (int y = 0; y < n; ++y) f(static_cast<int>(zi), y, 0.5f * s, s, (y + 0.5f) * s, (static_cast<int>(zi) + 0.5f) * s, scratch);
  });
}

}  // namespace

Volume reportClouds(const ReportCloudParams& p) {
  Volume v = composeLayers(p, 0);
  for (float& d : v.data) d = 1.0f - std::pow(p.sharpness, 255.0f * std::max(d - p.cover, 0.0f));
  return v;
}

Volume nubisShape(const NubisParams& p) {
  const int n = p.shape_size;
  Volume v = makeVolume(n, {"R", "G", "B", "A"});
  FbmParams fp;
  fp.octaves = 4;
  auto make = [&](int o, int scale) {
    return noise::PerlinNoise3(noise::hash(p.seed, 0x9e71, o), p.shape_cells * scale, p.shape_cells * scale, p.shape_cells * scale);
  };
  Fbm<noise::PerlinNoise3, decltype(make)> perlin(fp, make);
  const WorleyFbm base(noise::hash(p.seed, 0x3011), p.shape_cells);
  const WorleyFbm layers[3] = {WorleyFbm(noise::hash(p.seed, 0x3012), p.shape_cells * 2),
                               WorleyFbm(noise::hash(p.seed, 0x3013), p.shape_cells * 4),
                               WorleyFbm(noise::hash(p.seed, 0x3014), p.shape_cells * 8)};
  forRows(n, p.shape_cells, p.jobs, [&](int z, int y, float x0, float step, float fy, float fz, std::vector<float>& tmp) {
    std::vector<float> w(static_cast<size_t>(n)), layer(static_cast<size_t>(n));
    base.row(x0, step, fy, fz, n, w.data(), tmp);
    perlin.row(x0, step, n, layer.data(), fy, fz);
    for (int x = 0; x < n; ++x) {
      // Perlin fBm mapped to [0, 1] (its octave sum rarely leaves +-0.7), dilated by the Worley fBm.
      float pn = std::clamp(0.5f + 0.7f * layer[x], 0.0f, 1.0f);
      v.at(x, y, z, 0) = std::clamp(noise::remap(pn, w[x] - 1.0f, 1.0f, 0.0f, 1.0f), 0.0f, 1.0f);
    }
    for (int c = 0; c < 3; ++c) {
      const float k = static_cast<float>(2 << c);
      layers[c].row(x0 * k, step * k, fy * k, fz * k, n, layer.data(), tmp);
      for (int x = 0; x < n; ++x) v.at(x, y, z, 1 + c) = layer[x];
    }
  });
  return v;
}

Volume nubisDetail(const NubisParams& p) {
  const int n = p.detail_size;
  Volume v = makeVolume(n, {"R", "G", "B"});
  const WorleyFbm layers[3] = {WorleyFbm(noise::hash(p.seed, 0xde71), p.detail_cells),
                               WorleyFbm(noise::hash(p.seed, 0xde72), p.detail_cells * 2),
                               WorleyFbm(noise::hash(p.seed, 0xde73), p.detail_cells * 4)};
  forRows(n, p.detail_cells, p.jobs, [&](int z, int y, float x0, float step, float fy, float fz, std::vector<float>& tmp) {
    std::vector<float> layer(static_cast<size_t>(n));
    for (int c = 0; c < 3; ++c) {
      const float k = static_cast<float>(1 << c);
      layers[c].row(x0 * k, step * k, fy * k, fz * k, n, layer.data(), tmp);
      for (int x = 0; x < n; ++x) v.at(x, y, z, c) = layer[x];
    }
  });
  return v;
}

Image curlNoise(const NubisParams& p) {
  const int n = p.curl_size;
  FbmParams fp;
  fp.octaves = 3;
  auto make = [&](int o, int scale) { return noise::PerlinNoise2(noise::hash(p.seed, 0xc021, o), p.curl_cells * scale, p.curl_cells * scale); };
  Fbm<noise::PerlinNoise2, decltype(make)> psi(fp, make);
  std::vector<float> pot(static_cast<size_t>(n) * n);
  const float s = static_cast<float>(p.curl_cells) / static_cast<float>(n);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) pot[static_cast<size_t>(y) * n + x] = psi((x + 0.5f) * s, (y + 0.5f) * s);
  }
  Image img;
  img.width = img.height = n;
  img.channels = {"R", "G"};
  img.pixels.resize(static_cast<size_t>(n) * n * 2);
  float max_len = 0;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      auto at = [&](int xi, int yi) { return pot[static_cast<size_t>(wrap(yi, n)) * n + wrap(xi, n)]; };
      float dx = 0.5f * (at(x + 1, y) - at(x - 1, y)), dy = 0.5f * (at(x, y + 1) - at(x, y - 1));
      img.pixels[(static_cast<size_t>(y) * n + x) * 2] = dy;
      img.pixels[(static_cast<size_t>(y) * n + x) * 2 + 1] = -dx;
      max_len = std::max(max_len, std::sqrt(dx * dx + dy * dy));
    }
  }
  if (max_len > 0) {
    for (float& v : img.pixels) v /= max_len;
  }
  return img;
}

Image volumeAtlas(const Volume& v) {
  int cols = 1;
  while (cols * cols < v.nz) cols *= 2;
  int rows = (v.nz + cols - 1) / cols;
  Image img;
  img.width = cols * v.nx;
  img.height = rows * v.ny;
  img.channels = v.channels;
  const size_t nc = v.channels.size();
  img.pixels.assign(static_cast<size_t>(img.width) * img.height * nc, 0.0f);
  for (int z = 0; z < v.nz; ++z) {
    int ox = (z % cols) * v.nx, oy = (z / cols) * v.ny;
    for (int y = 0; y < v.ny; ++y) {
      for (int x = 0; x < v.nx; ++x) {
        for (size_t c = 0; c < nc; ++c) img.pixels[((static_cast<size_t>(oy + y)) * img.width + ox + x) * nc + c] = v.at(x, y, z, c);
      }
    }
  }
  img.attributes["atlas_grid"] = fmt::format("{} {}", cols, rows);
  img.attributes["volume_size"] = fmt::format("{} {} {}", v.nx, v.ny, v.nz);
  return img;
}

namespace {

std::vector<io::ExrPart> volumeParts(const Volume& v, const std::map<std::string, ImageAttribute>& attributes) {
  std::vector<io::ExrPart> parts(static_cast<size_t>(v.nz));
  const size_t slice = static_cast<size_t>(v.nx) * v.ny * v.channels.size();
  for (int z = 0; z < v.nz; ++z) {
    io::ExrPart& part = parts[static_cast<size_t>(z)];
    part.name = fmt::format("slice_{:03d}", z);
    part.image.width = v.nx;
    part.image.height = v.ny;
    part.image.channels = v.channels;
    part.image.pixels.assign(v.data.begin() + static_cast<long>(slice * z), v.data.begin() + static_cast<long>(slice * (z + 1)));
    part.image.attributes = attributes;
    part.image.attributes["slice"] = z;
    part.image.attributes["volume_size"] = fmt::format("{} {} {}", v.nx, v.ny, v.nz);
  }
  return parts;
}

void writeVolume(ArtifactSink& sink, const std::string& name, const Volume& v, bool atlas,
                 std::map<std::string, ImageAttribute> attributes, const io::ExrOptions& options) {
  io::writeExrPartsDirect(sink.file(name + ".exr"), volumeParts(v, attributes), options);
  if (atlas) {
    Image a = volumeAtlas(v);
    for (const auto& [k, value] : attributes) a.attributes[k] = value;
    io::writeExrDirect(sink.file(name + "_atlas.exr"), a, options);
  }
}

bool divides(int a, int b) { return b % a == 0; }

struct CloudVolumeRecipe {
  std::string method = "nubis";
  ReportCloudParams report;
  NubisParams nubis;
  bool atlas = true;
  std::string precision = "half";
};

const Schema<CloudVolumeRecipe>& cloudVolumeSchema() {
  using R = CloudVolumeRecipe;
  static const Schema<R> schema =
      Schema<R>()
          .choice("method", &R::method, {"report", "nubis"},
                  "report: the report's layered value noise; nubis: shape (Perlin-Worley + Worley fBm), detail and curl textures")
          .integer("size", [](auto& r) -> auto& { return r.report.size; }, 8, 256, "texels", "report: edge of the cube")
          .integer("cells", [](auto& r) -> auto& { return r.report.cells; }, 1, 256, "cells",
                   "report: lattice cells of the finest layer per axis (divides size; divisible by 2^(layers-1))")
          .integer("layers", [](auto& r) -> auto& { return r.report.layers; }, 1, 8, "", "report: number of layers (octaves)")
          .number("gain", [](auto& r) -> auto& { return r.report.gain; }, 0.0, 1.0, "", "report: weight of each finer layer against the coarser sum")
          .integer("blur", [](auto& r) -> auto& { return r.report.blur; }, 0, 8, "texels", "report: box blur radius after each combination")
          .number("cover", [](auto& r) -> auto& { return r.report.cover; }, 0.0, 1.0, "", "report: exponential filter cloud cover cut-off")
          .number("sharpness", [](auto& r) -> auto& { return r.report.sharpness; }, 0.5, 0.9999, "",
                  "report: exponential filter sharpness (closer to 1: softer)")
          .integer("shape_size", [](auto& r) -> auto& { return r.nubis.shape_size; }, 8, 256, "texels", "nubis: edge of the RGBA shape volume")
          .integer("shape_cells", [](auto& r) -> auto& { return r.nubis.shape_cells; }, 1, 32, "cells",
                   "nubis: base Worley/Perlin cells of the shape volume (divides shape_size)")
          .integer("detail_size", [](auto& r) -> auto& { return r.nubis.detail_size; }, 8, 128, "texels", "nubis: edge of the RGB detail volume")
          .integer("detail_cells", [](auto& r) -> auto& { return r.nubis.detail_cells; }, 1, 32, "cells",
                   "nubis: base Worley cells of the detail volume (divides detail_size)")
          .integer("curl_size", [](auto& r) -> auto& { return r.nubis.curl_size; }, 8, 1024, "texels", "nubis: edge of the 2D curl-noise map")
          .integer("curl_cells", [](auto& r) -> auto& { return r.nubis.curl_cells; }, 1, 64, "cells",
                   "nubis: Perlin cells of the curl potential (divides curl_size)")
          .boolean("atlas", &R::atlas, "also write each volume as a 2D flipbook atlas")
          .choice("precision", &R::precision, {"half", "float"}, "EXR pixel type");
  return schema;
}

}  // namespace

Generator cloudVolumeGenerator() {
  Generator g;
  g.name = "cloud_volume";
  g.version = 1;
  g.seeded = true;
  g.summary = "Tileable 3D cloud noise: the report's layered value-noise volume (method report) or Nubis-style shape, detail and curl textures (method nubis), as multi-part EXRs with one part per z slice.";
  g.params = cloudVolumeSchema().specs();
  static const std::vector<std::string> kReportKeys = {"size", "cells", "layers", "gain", "blur", "cover", "sharpness"};
  static const std::vector<std::string> kNubisKeys = {"shape_size", "shape_cells", "detail_size", "detail_cells", "curl_size", "curl_cells"};
  g.outputs = [](const Params& p) {
    bool atlas = p["atlas"].get<bool>();
    std::vector<std::string> out;
    if (p["method"] == "report") {
      out = {"volume.exr"};
      if (atlas) out.push_back("volume_atlas.exr");
    } else {
      out = {"shape.exr"};
      if (atlas) out.push_back("shape_atlas.exr");
      out.push_back("detail.exr");
      if (atlas) out.push_back("detail_atlas.exr");
      out.push_back("curl.exr");
    }
    return out;
  };
  g.check = [](const ConfigMap& map, Params& p, Params&) {
    const bool report = p["method"] == "report";
    for (const std::string& k : report ? kNubisKeys : kReportKeys) {
      if (map.has(k)) throw map.error(k, fmt::format("applies only to method {}; this asset uses method {}", report ? "nubis" : "report", p["method"].get<std::string>()));
      p.erase(k);
    }
    auto require = [&](const std::string& key, bool ok, const std::string& why) {
      if (!ok) throw map.error(key, why);
    };
    if (report) {
      int size = p["size"], cells = p["cells"], layers = p["layers"];
      require("cells", divides(cells, size), fmt::format("{} cells do not divide size {}: the layers would not tile on texel boundaries", cells, size));
      require("cells", cells % (1 << (layers - 1)) == 0, fmt::format("{} cells cannot be halved {} times for {} layers", cells, layers - 1, layers));
      require("layers", (size >> (layers - 1)) >= 2, fmt::format("{} layers need size >= {}", layers, 2 << (layers - 1)));
    } else {
      for (auto [size_key, cells_key] : {std::pair{"shape_size", "shape_cells"}, {"detail_size", "detail_cells"}, {"curl_size", "curl_cells"}}) {
        int size = p[size_key], cells = p[cells_key];
        require(cells_key, divides(cells, size), fmt::format("{} cells do not divide {} {}", cells, size_key, size));
      }
    }
  };
  g.generate = [](const Params& j, const GenerateContext& ctx, ArtifactSink& sink) {
    CloudVolumeRecipe r = cloudVolumeSchema().decode(j);
    io::ExrOptions options;
    options.half = r.precision == "half";
    const uint64_t seed = j["seed"].get<uint64_t>();
    const bool atlas = r.atlas;
    std::map<std::string, ImageAttribute> attrs = {{"generator", std::string("cloud_volume")}, {"seed", std::to_string(seed)}};
    if (r.method == "report") {
      ReportCloudParams& p = r.report;
      p.seed = seed;
      p.jobs = ctx.jobs;
      attrs["channels"] = std::string("Y: cloud density 0..1");
      writeVolume(sink, "volume", reportClouds(p), atlas, attrs, options);
      return;
    }
    NubisParams& p = r.nubis;
    p.seed = seed;
    p.jobs = ctx.jobs;
    attrs["channels"] = fmt::format("R: Perlin-Worley ({0} cells), G/B/A: inverted Worley fBm ({1}, {2}, {3} cells)", p.shape_cells,
                                    2 * p.shape_cells, 4 * p.shape_cells, 8 * p.shape_cells);
    writeVolume(sink, "shape", nubisShape(p), atlas, attrs, options);
    attrs["channels"] = fmt::format("R/G/B: inverted Worley fBm ({}, {}, {} cells)", p.detail_cells, 2 * p.detail_cells, 4 * p.detail_cells);
    writeVolume(sink, "detail", nubisDetail(p), atlas, attrs, options);
    Image curl = curlNoise(p);
    curl.attributes = {{"generator", std::string("cloud_volume")}, {"seed", std::to_string(seed)},
                       {"channels", std::string("R, G: curl of a Perlin fBm potential, -1..1")}};
    io::writeExrDirect(sink.file("curl.exr"), curl, options);
  };
  g.exportName = [](const Params& p) {
    return p["method"] == "report" ? fmt::format("clouds_report_{}", p["size"].get<int>())
                                   : fmt::format("clouds_{}", p["shape_size"].get<int>());
  };
  return g;
}

}  // namespace dusk::gen
