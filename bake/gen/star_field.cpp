// Star textures. See star_field.h.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#include "dusk/gen/star_field.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "dusk/io/exr_io.h"
#include "dusk/noise/random.h"

namespace dusk::gen {

namespace {

constexpr double kVegaLux = 2.54e-6;  // illuminance of a magnitude-0 star at the Earth, lux
constexpr double kCountSlope = 0.47;  // log10 of the star count brighter than m grows by this per magnitude

Image rgba(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.channels = {"R", "G", "B", "A"};
  img.pixels.assign(img.pixelCount() * 4, 0.0f);
  return img;
}

}  // namespace

Image starDome(const StarFieldParams& p) {
  Image img = rgba(p.size, p.size);
  noise::Rng rng(noise::hash(p.seed, 0x5a7d0e));
  const double center = 0.5 * p.size;
  const double r_max = p.radius * center;
  for (int i = 0; i < p.count; ++i) {
    // Uniform in the disc: r = R sqrt(u).
    double r = r_max * std::sqrt(rng.uniformDouble());
    double phi = 2.0 * std::numbers::pi * rng.uniformDouble();
    int x = static_cast<int>(std::floor(center + r * std::cos(phi)));
    int y = static_cast<int>(std::floor(center + r * std::sin(phi)));
    float shade = static_cast<float>(p.shade_min + (p.shade_max - p.shade_min) * rng.uniformDouble());
    if (x < 0 || y < 0 || x >= p.size || y >= p.size) continue;
    float* px = &img.pixels[(static_cast<size_t>(y) * p.size + x) * 4];
    for (int c = 0; c < 4; ++c) px[c] = std::max(px[c], shade);
  }
  return img;
}

Image starEquirect(const StarFieldParams& p) {
  const int w = p.equirect_width, h = p.equirect_width / 2;
  Image img = rgba(w, h);
  noise::Rng rng(noise::hash(p.seed, 0xe9d1ec7));
  const double lo = std::pow(10.0, kCountSlope * p.magnitude_min);
  const double hi = std::pow(10.0, kCountSlope * p.magnitude_limit);
  const double texel = (2.0 * std::numbers::pi / w) * (std::numbers::pi / h);
  for (int i = 0; i < p.equirect_stars; ++i) {
    double y = 2.0 * rng.uniformDouble() - 1.0;  // uniform on the sphere
    double phi = 2.0 * std::numbers::pi * rng.uniformDouble();
    double s = std::sqrt(std::max(0.0, 1.0 - y * y));
    double x = s * std::cos(phi), z = s * std::sin(phi);
    double m = std::log10(lo + (hi - lo) * rng.uniformDouble()) / kCountSlope;
    double u = 0.5 + std::atan2(-z, x) / (2.0 * std::numbers::pi);
    double theta = std::acos(std::clamp(y, -1.0, 1.0));
    int px = std::min(w - 1, static_cast<int>(u * w));
    int py = std::min(h - 1, static_cast<int>(theta / std::numbers::pi * h));
    double row_theta = (py + 0.5) * std::numbers::pi / h;
    double luminance = kVegaLux * std::pow(10.0, -0.4 * m) / (texel * std::sin(row_theta));
    float* out = &img.pixels[(static_cast<size_t>(py) * w + px) * 4];
    for (int c = 0; c < 3; ++c) out[c] += static_cast<float>(luminance);
    out[3] = 1.0f;
  }
  return img;
}

namespace {

const Schema<StarFieldParams>& starFieldSchema() {
  using P = StarFieldParams;
  static const Schema<P> schema = Schema<P>()
      .integer("size", &P::size, 16, 8192, "texels", "width and height of the dome image")
      .integer("count", &P::count, 0, 1000000, "", "stars in the dome image")
      .number("radius", &P::radius, 0.01, 1.0, "", "radius of the star circle, as a fraction of half the image")
      .number("shade_min", &P::shade_min, 0.0, 1.0, "", "darkest star shade in the dome image")
      .number("shade_max", &P::shade_max, 0.0, 1.0, "", "brightest star shade in the dome image")
      .integer("equirect_width", &P::equirect_width, 0, 16384, "texels", "width of the equirectangular star map (height = width / 2); 0: none")
      .integer("equirect_stars", &P::equirect_stars, 0, 10000000, "", "stars on the whole sphere")
      .number("magnitude_min", &P::magnitude_min, -5.0, 10.0, "mag", "apparent magnitude of the brightest possible star")
      .number("magnitude_limit", &P::magnitude_limit, -5.0, 15.0, "mag", "apparent magnitude of the faintest star")
      .seed(&P::seed);
  return schema;
}

void annotate(Image& img, const StarFieldParams& p, const char* what, const char* units) {
  img.attributes["generator"] = std::string("star_field");
  img.attributes["image"] = std::string(what);
  img.attributes["seed"] = std::to_string(p.seed);
  img.attributes["units"] = std::string(units);
}

}  // namespace

Generator starFieldGenerator() {
  Generator g;
  g.name = "star_field";
  g.version = 1;
  g.seeded = true;
  g.summary = "Night-sky stars: the report's square dome image (dome.exr) and an equirectangular radiance star map (equirect.exr).";
  g.params = starFieldSchema().specs();
  g.outputs = [](const Params& p) {
    std::vector<std::string> out = {"dome.exr"};
    if (p["equirect_width"].get<int>() > 0) out.push_back("equirect.exr");
    return out;
  };
  g.check = [](const ConfigMap& map, Params& p, Params&) {
    if (p["shade_min"].get<double>() > p["shade_max"].get<double>()) {
      throw map.error("shade_min", fmt::format("must not exceed shade_max ({})", p["shade_max"].get<double>()));
    }
    if (p["magnitude_min"].get<double>() >= p["magnitude_limit"].get<double>()) {
      throw map.error("magnitude_min", fmt::format("must be below magnitude_limit ({})", p["magnitude_limit"].get<double>()));
    }
    int w = p["equirect_width"];
    if (w != 0 && (w < 16 || w % 2 != 0)) {
      throw map.error("equirect_width", fmt::format("expected 0 or an even width of at least 16, got {}", w));
    }
  };
  g.generate = [](const Params& j, const GenerateContext&, ArtifactSink& sink) {
    const StarFieldParams p = starFieldSchema().decode(j);
    io::ExrOptions half;
    half.half = true;
    Image dome = starDome(p);
    annotate(dome, p, "dome", "display-referred shade 0..1");
    io::writeExrDirect(sink.file("dome.exr"), dome, half);
    if (p.equirect_width > 0) {
      Image sky = starEquirect(p);
      annotate(sky, p, "equirect", "cd/m2");
      io::ExrOptions full;  // star luminances span 1e-7..1e3 cd/m2 and more: float, not half
      io::writeExrDirect(sink.file("equirect.exr"), sky, full);
    }
  };
  g.exportName = [](const Params& p) { return fmt::format("star_field_{}", p["size"].get<int>()); };
  return g;
}

}  // namespace dusk::gen
