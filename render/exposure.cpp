// The camera's exposure; see exposure.h.
#include "dusk/render/exposure.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dusk/error.h"

namespace dusk::render {

ExposureSettings readExposure(const ConfigMap& r) {
  ExposureSettings e;
  if (!r.has("exposure")) return e;
  if (!r.isMap("exposure")) {
    try {
      if (r.string("exposure") == "auto") {
        e.mode = ExposureSettings::Mode::kAuto;
        return e;
      }
      e.stops = r.number("exposure", -20, 20);
      return e;
    } catch (const Error&) {
      throw r.error("exposure", "expected a number of stops in -20..20, auto, {ev100: N} or {auto: true, compensation: stops, min_ev100: N, smoothing: frames}");
    }
  }
  const ConfigMap m = r.map("exposure");
  if (m.has("ev100")) {
    e.mode = ExposureSettings::Mode::kEv100;
    e.ev100 = m.number("ev100", -20, 30);
    m.finish();
    return e;
  }
  if (!m.boolean("auto")) throw m.error("auto", "expected auto: true (or give ev100)");
  e.mode = ExposureSettings::Mode::kAuto;
  e.compensation = m.number("compensation", -10, 10, 1.0);
  e.min_ev100 = m.number("min_ev100", -20, 30, -10.0);
  e.smoothing = m.number("smoothing", 0, 8, 0.5);
  m.finish();
  return e;
}

FieldSpec exposureSpec() {
  FieldSpec f = fieldSpec("exposure", FieldType::kString, "",
                          "the previews' exposure: a number of stops (scene units), {ev100: N}, or auto / {auto: true, compensation: stops, "
                          "min_ev100: N, smoothing: frames} (metered, frame-independent; sky.model: physical); the EXR stays absolute");
  f.fallback = 0.0;
  f.default_doc = "`auto` with the physical sky, `0.0` (stops) with the gradient";
  return f;
}

nlohmann::json exposureJsonSchema() {
  return {{"description", exposureSpec().doc},
          {"anyOf",
           {{{"type", "number"}, {"minimum", -20}, {"maximum", 20}},
            {{"const", "auto"}},
            {{"type", "object"}, {"properties", {{"ev100", {{"type", "number"}, {"minimum", -20}, {"maximum", 30}}}}}, {"required", {"ev100"}}, {"additionalProperties", false}},
            {{"type", "object"},
             {"properties",
              {{"auto", {{"const", true}}},
               {"compensation", {{"type", "number"}, {"minimum", -10}, {"maximum", 10}}},
               {"smoothing", {{"type", "number"}, {"minimum", 0}, {"maximum", 8}}},
               {"min_ev100", {{"type", "number"}, {"minimum", -20}, {"maximum", 30}}}}},
             {"required", {"auto"}},
             {"additionalProperties", false}}}}};
}

double exposureScale(double ev100) { return 1.0 / (1.2 * std::exp2(ev100)); }
double ev100OfLuminance(double luminance) { return std::log2(luminance * 100.0 / 12.5); }

double heldEv100(double ev100, double min_ev100) { return min_ev100 + std::log2(1.0 + std::exp2(ev100 - min_ev100)); }

double smoothedReading(const std::function<double(double)>& reading, int frame, double sigma) {
  if (sigma <= 0.0) return reading(static_cast<double>(frame));
  // Weighted least squares of y = a + b k + c k^2; with weights symmetric in k the odd sums vanish
  // and a = (S4 T0 - S2 T2) / (S0 S4 - S2^2), Sn = sum w k^n, Tn = sum w k^n y.
  const int reach = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  double s0 = 0.0, s2 = 0.0, s4 = 0.0, t0 = 0.0, t2 = 0.0;
  for (int k = -reach; k <= reach; ++k) {
    const double w = std::exp(-0.5 * k * k / (sigma * sigma)), y = reading(static_cast<double>(frame + k)), k2 = double(k) * k;
    s0 += w;
    s2 += w * k2;
    s4 += w * k2 * k2;
    t0 += w * y;
    t2 += w * k2 * y;
  }
  const double det = s0 * s4 - s2 * s2;
  return det > 1e-12 * s0 * s4 ? (s4 * t0 - s2 * t2) / det : t0 / s0;
}

}  // namespace dusk::render
