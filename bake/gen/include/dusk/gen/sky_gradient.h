// sky_gradient — the report's colour-gradient texture for the atmospheric dome (chapter 4.2.2,
// figure 4.2a), generated from parameters instead of painted.
//
// u (x, `width` texels) is the time of day: 0 = full day, `sunset` = sunset/sunrise, 1 = full
// night (a renderer walks it from left to right through the evening and back in the morning).
// v (y, `height` texels) is the height on the dome: row 0 = zenith, the last row = horizon.
// Colour = wd·day(v) + ws·sunset(v) + wn·night(v), with wd = 1 - smoothstep(sunset - w, sunset, u),
// wn = smoothstep(sunset, sunset + w, u), ws = 1 - wd - wn, w = `sunset_width`, and each period's
// colour mix(zenith, horizon, v^`horizon_exponent`). Alpha = 1 - wn·(1 - `night_alpha`): at night
// the dome becomes transparent so the star texture shows through: sky = RGB + (1 - A) · stars.
// Linear Rec.709 RGB premultiplied by A (OpenEXR's associated alpha), half floats.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#pragma once

#include <array>

#include "dusk/gen/registry.h"
#include "dusk/image.h"

namespace dusk::gen {

struct SkyGradientParams {
  int width = 256;
  int height = 128;
  std::array<float, 3> day_zenith{0.10f, 0.25f, 0.65f}, day_horizon{0.55f, 0.70f, 0.90f};
  std::array<float, 3> sunset_zenith{0.20f, 0.18f, 0.40f}, sunset_horizon{1.00f, 0.45f, 0.15f};
  std::array<float, 3> night_zenith{0.002f, 0.003f, 0.010f}, night_horizon{0.010f, 0.012f, 0.025f};
  float sunset = 0.5f;
  float sunset_width = 0.2f;
  float horizon_exponent = 1.5f;
  float night_alpha = 0.0f;
};

Image skyGradient(const SkyGradientParams& p);

Generator skyGradientGenerator();

}  // namespace dusk::gen
