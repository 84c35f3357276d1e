// The camera's exposure (render.exposure), one setting for the previews of every sky model:
//
//   exposure: 0.0             # stops: the previews times 2^stops (the scene's relative units)
//   exposure: {ev100: 14}     # a photographer's exposure value at ISO 100
//   exposure: auto            # metered, frame-independent (physical sky only)
//   exposure: {auto: true, compensation: 0.5, min_ev100: -6, smoothing: 1.0}
//
// EV100 to the previews' scale: the saturation-based sensitivity of ISO 12232, as Lagarde and de
// Rousiers ("Moving Frostbite to Physically Based Rendering", SIGGRAPH 2014 course, 4.6) use it: the
// luminance that saturates the sensor is L_max = 1.2 x 2^EV100 cd/m2, and the preview is the scene
// times 1 / L_max. The EXR stays absolute; the frame's EV100 and scale are its attributes.
//
// auto meters each frame from the scene at its own time and at neighbouring times: at instant t,
// the log-average luminance of what the atmosphere model and the terrain show over a 16x9 grid of
// the camera's view: the land where a ray meets the heightmap (Lambertian, albedo 0.15, under the
// sun through the air and the sky's irradiance), below the horizon the sea in a scene with water
// (the sky mirrored, with water's Fresnel reflectance) or else the model's sunlit ground, and the
// sky above it (a coarse sky-view table),
// without the sun's disc; EV100(t) = log2(L_avg x 100 / 12.5)
// (the reflected-light meter's calibration K = 12.5, ISO 2720), less `compensation`, held at or
// above `min_ev100` (the camera's longest exposure; default -10, about 30 s at f/1.4 and ISO 6400,
// a night-sky exposure) by a soft floor, min + log2(1 + 2^(EV - min)), so that the exposure eases
// onto its limit instead of stopping there from one frame to the next.
// A frame's EV100 is those readings at its time and at +- 1..ceil(3 sigma) frames smoothed by a
// local quadratic fit (Gaussian weights of sigma = `smoothing` frames, default 0.5; 0: the frame's
// own reading), which keeps the ramp of a sunset and its bend where a weighted mean would pull the
// dusk toward the night. The model's readings are smooth in time already (tests/cli/cases/
// render_exposure_flicker measures it); the smoothing is for camera paths that turn quickly, and
// a wide one (1.5 frames) misses a sunset's exposure by 2.5 stops when frames are half an hour apart.
// `compensation`: stops brighter (default +1, what a photographer gives a
// frame full of bright sky, which a reflected-light meter underexposes). Each frame's value depends
// only on the scene and its frame number: a range split over machines gives the same bytes, and a
// day-to-night sequence ramps smoothly.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>

#include "dusk/config.h"
#include "dusk/schema.h"

namespace dusk::render {

struct ExposureSettings {
  enum class Mode { kStops, kEv100, kAuto } mode = Mode::kStops;
  double stops = 0.0;         // kStops
  double ev100 = 15.0;        // kEv100
  double compensation = 1.0;  // kAuto, stops (+ brighter)
  double min_ev100 = -10.0;   // kAuto
  double smoothing = 0.5;     // kAuto: sigma, frames
};

// The smoothed reading at `frame` (see above): reading(t) at t = frame + k, |k| <= ceil(3 sigma),
// fitted by a Gaussian-weighted quadratic in k, evaluated at k = 0.
double smoothedReading(const std::function<double(double)>& reading, int frame, double sigma);
// The soft floor above.
double heldEv100(double ev100, double min_ev100);

// Reads render.exposure (a number, `auto` or a mapping); config Errors at the key.
ExposureSettings readExposure(const ConfigMap& render);
// Its docs and JSON Schema.
FieldSpec exposureSpec();
nlohmann::json exposureJsonSchema();

// The previews' scale for an EV100 (1 / (1.2 x 2^EV100)).
double exposureScale(double ev100);
// EV100 of a reflected-light reading of luminance L (cd/m2): log2(L x 100 / 12.5).
double ev100OfLuminance(double luminance);

}  // namespace dusk::render
