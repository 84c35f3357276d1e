// The sky colour gradient. See sky_gradient.h.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#include "dusk/gen/sky_gradient.h"

#include <fmt/format.h>

#include <cmath>

#include "dusk/io/exr_io.h"

namespace dusk::gen {

namespace {

float smoothstep(float a, float b, float x) {
  float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

std::array<float, 3> mix(const std::array<float, 3>& a, const std::array<float, 3>& b, float t) {
  return {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t};
}

}  // namespace

Image skyGradient(const SkyGradientParams& p) {
  Image img;
  img.width = p.width;
  img.height = p.height;
  img.channels = {"R", "G", "B", "A"};
  img.pixels.resize(img.pixelCount() * 4);
  for (int y = 0; y < p.height; ++y) {
    const float v = p.height > 1 ? static_cast<float>(y) / static_cast<float>(p.height - 1) : 0.0f;
    const float h = std::pow(v, p.horizon_exponent);
    const auto day = mix(p.day_zenith, p.day_horizon, h), sunset = mix(p.sunset_zenith, p.sunset_horizon, h),
               night = mix(p.night_zenith, p.night_horizon, h);
    for (int x = 0; x < p.width; ++x) {
      const float u = p.width > 1 ? static_cast<float>(x) / static_cast<float>(p.width - 1) : 0.0f;
      const float wd = 1.0f - smoothstep(p.sunset - p.sunset_width, p.sunset, u);
      const float wn = smoothstep(p.sunset, p.sunset + p.sunset_width, u);
      const float ws = 1.0f - wd - wn;
      float* px = &img.pixels[(static_cast<size_t>(y) * p.width + x) * 4];
      px[3] = 1.0f - wn * (1.0f - p.night_alpha);
      for (int c = 0; c < 3; ++c) px[c] = px[3] * (wd * day[c] + ws * sunset[c] + wn * night[c]);  // premultiplied
    }
  }
  return img;
}

namespace {

const Schema<SkyGradientParams>& skyGradientSchema() {
  using P = SkyGradientParams;
  static const Schema<P> schema = Schema<P>()
      .integer("width", &P::width, 2, 4096, "texels", "time-of-day samples (x)")
      .integer("height", &P::height, 2, 4096, "texels", "zenith-to-horizon samples (y)")
      .numbers("day_zenith", &P::day_zenith, 0.0, 100.0, "", "day colour at the zenith, linear Rec.709")
      .numbers("day_horizon", &P::day_horizon, 0.0, 100.0, "", "day colour at the horizon")
      .numbers("sunset_zenith", &P::sunset_zenith, 0.0, 100.0, "", "sunset colour at the zenith")
      .numbers("sunset_horizon", &P::sunset_horizon, 0.0, 100.0, "", "sunset colour at the horizon")
      .numbers("night_zenith", &P::night_zenith, 0.0, 100.0, "", "night colour at the zenith")
      .numbers("night_horizon", &P::night_horizon, 0.0, 100.0, "", "night colour at the horizon")
      .number("sunset", &P::sunset, 0.0, 1.0, "", "u of sunset/sunrise (0 = day, 1 = night)")
      .number("sunset_width", &P::sunset_width, 0.01, 0.5, "", "u range over which day turns to sunset and sunset to night")
      .number("horizon_exponent", &P::horizon_exponent, 0.05, 10.0, "", "shape of the zenith-to-horizon blend (v^exponent)")
      .number("night_alpha", &P::night_alpha, 0.0, 1.0, "", "alpha of the dome at full night (0: stars fully visible)");
  return schema;
}

}  // namespace

Generator skyGradientGenerator() {
  Generator g;
  g.name = "sky_gradient";
  g.version = 1;
  g.summary = "The report's sky colour gradient: time of day along x, height on the dome along y, alpha at night for the stars; linear RGBA half EXR.";
  g.params = skyGradientSchema().specs();
  g.outputs = [](const Params&) { return std::vector<std::string>{"exr"}; };
  g.check = [](const ConfigMap& map, Params& p, Params&) {
    const double s = p["sunset"], w = p["sunset_width"];
    if (s - w < 0.0 || s + w > 1.0) {
      throw map.error("sunset_width", fmt::format("sunset {} ± {} leaves the 0..1 range: day and night must both be reached", s, w));
    }
  };
  g.generate = [](const Params& j, const GenerateContext&, ArtifactSink& sink) {
    const SkyGradientParams p = skyGradientSchema().decode(j);
    Image img = skyGradient(p);
    img.attributes = {{"generator", std::string("sky_gradient")}, {"color_space", std::string("linear Rec.709")},
                      {"u", std::string("time of day: 0 day, sunset, 1 night")}, {"v", std::string("0 zenith, 1 horizon")}};
    io::ExrOptions half;
    half.half = true;
    io::writeExrDirect(sink.file("exr"), img, half);
  };
  g.exportName = [](const Params& p) { return fmt::format("sky_gradient_{}x{}", p["width"].get<int>(), p["height"].get<int>()); };
  return g;
}

}  // namespace dusk::gen
