// Normal maps from heightmaps. See normal_map.h. Scharr's kernel: H. Scharr, "Optimal Operators in
// Digital Image Processing" (PhD thesis, Heidelberg, 2000).
#include "dusk/gen/normal_map.h"

#include <fmt/format.h>

#include <cmath>

#include "dusk/io/exr_io.h"
#include "dusk/parallel.h"

namespace dusk::gen {

Image normalMap(const Heightmap& h, const NormalMapParams& p) {
  Image out;
  out.width = h.width;
  out.height = h.height;
  out.channels = {"R", "G", "B"};
  out.pixels.resize(static_cast<size_t>(h.width) * h.height * 3);
  const bool wrap = p.edges == "wrap";
  auto at = [&](int x, int y) {
    if (wrap) {
      x = ((x % h.width) + h.width) % h.width;
      y = ((y % h.height) + h.height) % h.height;
    } else {
      x = std::clamp(x, 0, h.width - 1);
      y = std::clamp(y, 0, h.height - 1);
    }
    return static_cast<double>(h.at(x, y));
  };
  // Cross-axis smoothing weights (sum 1): central 0/1/0, Sobel 1/2/1, Scharr 3/10/3.
  const double side = p.method == "sobel" ? 0.25 : p.method == "scharr" ? 3.0 / 16.0 : 0.0;
  const double mid = 1.0 - 2.0 * side;
  const double k = p.height_scale / (2.0 * h.texel_size);
  const double ysign = p.convention == "directx" ? -1.0 : 1.0;
  parallelFor(static_cast<size_t>(h.height), p.jobs, [&](size_t yi) {
    const int y = static_cast<int>(yi);
    for (int x = 0; x < h.width; ++x) {
      auto dx = [&](int yy) { return at(x + 1, yy) - at(x - 1, yy); };
      auto dy = [&](int xx) { return at(xx, y + 1) - at(xx, y - 1); };
      const double gx = k * (side * dx(y - 1) + mid * dx(y) + side * dx(y + 1));      // dh/dx, x east
      const double grow = k * (side * dy(x - 1) + mid * dy(x) + side * dy(x + 1));    // dh/d(row), rows go south
      // Tangent y is north (up in the image) for OpenGL: dh/dy_north = -dh/d(row).
      const double nx = -gx, ny = ysign * grow, nz = 1.0;
      const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
      float* px = &out.pixels[(yi * static_cast<size_t>(h.width) + static_cast<size_t>(x)) * 3];
      px[0] = static_cast<float>(nx / len);
      px[1] = static_cast<float>(ny / len);
      px[2] = static_cast<float>(nz / len);
    }
  });
  return out;
}

Image normalMip(const Image& level) {
  Image out;
  out.width = std::max(1, level.width / 2);
  out.height = std::max(1, level.height / 2);
  out.channels = level.channels;
  out.pixels.resize(static_cast<size_t>(out.width) * out.height * 3);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      double n[3] = {0, 0, 0};
      for (int dy = 0; dy < 2; ++dy) {
        for (int dx = 0; dx < 2; ++dx) {
          const int sx = std::min(2 * x + dx, level.width - 1), sy = std::min(2 * y + dy, level.height - 1);
          for (int c = 0; c < 3; ++c) n[c] += level.at(sx, sy, static_cast<size_t>(c));
        }
      }
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int c = 0; c < 3; ++c) out.pixels[(static_cast<size_t>(y) * out.width + x) * 3 + c] = static_cast<float>(len > 0 ? n[c] / len : (c == 2 ? 1.0 : 0.0));
    }
  }
  return out;
}

namespace {

struct NormalMapRecipe {
  std::string heightmap;
  NormalMapParams map;
  std::string precision = "half";
  bool mips = false;
};

const Schema<NormalMapRecipe>& normalMapSchema() {
  using R = NormalMapRecipe;
  static const Schema<R> schema =
      Schema<R>()
          .asset("heightmap", &R::heightmap, {"island_heightmap", "heightmap_file"}, "", "the heightmap asset")
          .required()
          .choice("method", [](auto& r) -> auto& { return r.map.method; }, {"central", "sobel", "scharr"}, "gradient filter")
          .choice("convention", [](auto& r) -> auto& { return r.map.convention; }, {"opengl", "directx"},
                  "green channel: opengl (Y+, north) or directx (Y-)")
          .choice("edges", [](auto& r) -> auto& { return r.map.edges; }, {"clamp", "wrap"}, "clamp, or wrap for tileable heightmaps")
          .number("height_scale", [](auto& r) -> auto& { return r.map.height_scale; }, 0.0, 1000.0, "", "exaggeration of the heights")
          .choice("precision", &R::precision, {"half", "float"}, "EXR pixel type")
          .boolean("mips", &R::mips, "write every mip level (one EXR part each)");
  return schema;
}

}  // namespace

Generator normalMapGenerator() {
  Generator g;
  g.name = "normal_map";
  g.version = 1;
  g.summary = "Tangent-space normals of a heightmap asset (OpenGL or DirectX green), half or float xyz, optional renormalized mip chain.";
  g.params = normalMapSchema().specs();
  g.outputs = [](const Params&) { return std::vector<std::string>{"exr"}; };
  g.generate = [](const Params& j, const GenerateContext& ctx, ArtifactSink& sink) {
    Heightmap h = io::readHeightmap(ctx.inputs.at("heightmap"));
    NormalMapRecipe r = normalMapSchema().decode(j);
    NormalMapParams& p = r.map;
    p.jobs = ctx.jobs;
    Image n = normalMap(h, p);
    n.attributes = {{"generator", std::string("normal_map")}, {"kind", std::string("normal_map")}, {"space", std::string("tangent")},
                    {"convention", p.convention}, {"encoding", std::string("signed xyz")}};
    io::ExrOptions options;
    options.half = r.precision == "half";
    if (!r.mips) {
      io::writeExrDirect(sink.file("exr"), n, options);
      return;
    }
    std::vector<io::ExrPart> levels;
    for (int level = 0;; ++level) {
      levels.push_back({fmt::format("mip_{}", level), n});
      if (n.width == 1 && n.height == 1) break;
      Image next = normalMip(n);
      next.attributes = n.attributes;
      n = std::move(next);
    }
    io::writeExrPartsDirect(sink.file("exr"), levels, options);
  };
  g.exportName = [](const Params& p) { return fmt::format("normal_map_{}", p["convention"].get<std::string>()); };
  return g;
}

}  // namespace dusk::gen
