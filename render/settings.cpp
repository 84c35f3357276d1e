// The render section's schema and reader. See settings.h; every key is declared here once.
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#include "dusk/render/settings.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace dusk::render {

namespace {

using sequence::LensSettings;
using sequence::ShutterSettings;

FieldSpec countOf(FieldSpec f, int count) {
  f.count = count;
  return f;
}

FieldSpec choicesOf(FieldSpec f, std::vector<std::string> choices) {
  f.choices = std::move(choices);
  return f;
}

// A frame pattern (EXR frames, previews): a run of '#' or %04d is the frame number.
FramePattern patternAt(const ConfigMap& map, const std::string& key, const std::string& text) {
  auto p = parseFramePattern(text);
  if (!p) throw map.error(key, fmt::format("\"{}\" has no frame number: use a run of # or %04d, e.g. renders/island.####.exr", text));
  return *p;
}

const Schema<ShutterSettings>& shutterSchema() {
  using S = ShutterSettings;
  static const Schema<S> schema =
      Schema<S>()
          .check([](const ConfigMap& map, S&) {
            if (map.has("shutter") && map.has("shutter_angle")) {
              throw map.error("shutter_angle", "give shutter (frames) or shutter_angle (degrees), not both");
            }
          })
          .number("shutter", &S::shutter, 0, 1, "frames",
                  "exact motion blur: the samples' times spread over the shutter interval; everything animated (camera, sun, clouds, wind, "
                  "water) moves within it")
          .custom(fieldSpec("shutter_angle", FieldType::kNumber, "degrees", "the shutter as an angle instead (180° = 0.5 frames)", 0, 360),
                  [](const S&) { return nlohmann::json(); },
                  Schema<S>::Reader([](const ConfigMap& map, S& s, const ReadContext&) {
                    if (map.has("shutter_angle")) s.shutter = map.number("shutter_angle", 0, 360) / 360.0;
                  }))
          .optional()
          .choice("position", &S::position,
                  std::vector<std::pair<std::string, S::Position>>{
                      {"start", S::Position::kStart}, {"center", S::Position::kCenter}, {"end", S::Position::kEnd}},
                  "where the shutter interval lies relative to the frame (as Blender's)");
  return schema;
}

const Schema<LensSettings>& lensSchema() {
  using S = LensSettings;
  static const Schema<S> schema =
      Schema<S>()
          .number("f_stop", &S::f_stop, 0.1, 1000, "", "thin-lens depth of field over the samples: aperture diameter = focal length / f-stop")
          .number("focus_distance", &S::focus_distance, kNearPlane, 1e6, "m",
                  "distance of the plane in focus (along the view axis); keyframes may set `focus` instead (a rack focus)")
          .number("sensor_width", &S::sensor_width, 1, 1000, "mm", "with the horizontal field of view, gives the focal length (Blender's sensor fit horizontal)")
          .integer("blades", &S::blades, 0, 64, "", "aperture shape: 0 round, 3 or more a regular polygon")
          .check([](const ConfigMap& map, S& s) {
            if (s.blades == 1 || s.blades == 2) throw map.error("blades", "0 (a round aperture) or 3 and more");
          })
          .number("blade_rotation", &S::rotation_deg, -360, 360, "degrees", "rotation of the polygonal aperture");
  return schema;
}

const Schema<TimeSettings>& timeSchema() {
  using S = TimeSettings;
  static const Schema<S> schema =
      Schema<S>()
          .check([](const ConfigMap& map, S&) {
            if (!map.has("utc_start")) return;
            for (const char* key : {"start", "end"}) {
              if (map.has(key)) throw map.error(key, "a UTC timeline takes utc_start, utc_end and step; start and end are local solar hours");
            }
          })
          .number("start", &S::start, 0, 24, "hours", "day timeline: local solar time of the first frame")
          .number("end", &S::end, 0, 48, "hours", "day timeline: local solar time of the last frame (linear in between)")
          .string("utc_start", &S::utc_start, "UTC timeline: the first frame's instant, ISO 8601 (`2026-06-21T04:00:00Z`); the sun is then the real one")
          .defaultDoc("none")
          .string("utc_end", &S::utc_end, "UTC timeline: the last instant (inclusive)")
          .defaultDoc("none")
          .onlyWith("utc_start")
          .number("step", &S::step, 0.001, 1e9, "s", "UTC timeline: seconds between frames")
          .onlyWith("utc_start")
          .check([](const ConfigMap& map, S& s) {
            if (s.utc_start.empty()) return;
            s.utc_end = map.string("utc_end");  // both required for a UTC timeline
            s.step = map.number("step", 0.001, 1e9);
          });
  return schema;
}

const Schema<light::SunSettings>& sunSchema() {
  using S = light::SunSettings;
  using Model = S::Model;
  static const Schema<S> schema =
      Schema<S>()
          .custom(choicesOf(fieldSpec("model", FieldType::kChoice, "",
                                      "`orbit`: a daily circle at a fixed declination; `spa`: NREL's Solar Position Algorithm for the place "
                                      "and each frame's UTC instant (the refracted topocentric elevation), as `dusk sun` prints it"),
                            {"orbit", "spa"}),
                  [](const S&) { return nlohmann::json(); },
                  Schema<S>::Reader([](const ConfigMap& map, S& s, const ReadContext&) {
                    // s.model is the timeline's: spa for a UTC timeline, orbit for local solar hours.
                    if (!map.has("model")) return;
                    const bool spa = map.choice("model", {"orbit", "spa"}) == "spa";
                    if (spa && s.model == Model::kOrbit) {
                      throw map.error("model", "the spa model needs a UTC timeline: time: {utc_start: ..., utc_end: ..., step: ...}");
                    }
                    if (!spa && s.model == Model::kSpa) {
                      throw map.error("model", "a UTC timeline uses the real sun: model spa (orbit takes local solar hours, time: {start, end})");
                    }
                  }))
          .optional()
          .defaultDoc("`orbit` for day timelines, `spa` for UTC ones")
          .check([](const ConfigMap& map, S& s) {
            if (s.model == Model::kSpa) {
              if (map.has("declination")) throw map.error("declination", "only for model orbit; the spa sun's declination follows from the date");
              return;
            }
            for (const char* key : {"longitude", "elevation", "pressure", "temperature", "delta_t"}) {
              if (map.has(key)) throw map.error(key, "only for model spa, with a UTC timeline");
            }
          })
          .custom(fieldSpec("latitude", FieldType::kNumber, "degrees", "orbit: tilt of the sun's daily circle; spa: the observer's latitude", -90, 90),
                  [](const S& s) { return nlohmann::json(s.orbit.latitude_deg); },
                  Schema<S>::Setter([](S& s, const nlohmann::json& j) { s.orbit.latitude_deg = s.observer.latitude_deg = j.get<double>(); }))
          .number("declination", [](auto& s) -> auto& { return s.orbit.declination_deg; }, -23.44, 23.44, "degrees",
                  "orbit only: the season (0: equinox)")
          .number("longitude", [](auto& s) -> auto& { return s.observer.longitude_deg; }, -180, 180, "degrees", "spa only: the observer, east positive")
          .number("elevation", [](auto& s) -> auto& { return s.observer.elevation_m; }, -6500000, 1e7, "m", "spa only: the observer's height")
          .number("pressure", [](auto& s) -> auto& { return s.observer.pressure_mbar; }, 0, 5000, "mbar", "spa only: air pressure for the refraction")
          .number("temperature", [](auto& s) -> auto& { return s.observer.temperature_c; }, -272.99, 6000, "°C", "spa only: air temperature for the refraction")
          .number("delta_t", &S::delta_t, -8000, 8000, "s", "spa only: ΔT = TT - UT")
          .defaultDoc("Espenak & Meeus (2006) for the frame's date")
          .number("intensity", [](auto& s) -> auto& { return s.light.intensity; }, 0, 1e6, "", "scene-linear sun irradiance at the zenith")
          .number("ambient", [](auto& s) -> auto& { return s.light.ambient; }, 0, 1e6, "", "scene-linear sky light at noon");
  return schema;
}

const Schema<scene::TerrainSettings>& terrainSchema() {
  using S = scene::TerrainSettings;
  static const std::vector<std::string> kHeightmaps = {"island_heightmap", "heightmap_file"};
  static const Schema<S> schema =
      Schema<S>()
          .asset("heightmap", &S::heightmap, kHeightmaps, "island", "the terrain's heights")
          .asset("normal_map", &S::normal_map, {"normal_map"}, "island_normals", "its normals")
          .asset("materials", &S::materials, {"terrain_materials"}, "materials", "its material layers")
          .integer("stride", &S::stride, 1, 64, "texels", "heightmap texels per quad at the finest LOD level")
          .integer("grid", &S::grid, 4, 256, "quads", "quads per side of an LOD patch, a multiple of 4 (patches split into quadrants)")
          .check([](const ConfigMap& map, S& s) {
            if (s.grid % 4 != 0) throw map.error("grid", fmt::format("expected a multiple of 4 (patches split into quadrants), got {}", s.grid));
          })
          .number("lod_distance", &S::lod_distance, 1, 1e7, "m", "range of the finest LOD level; every coarser level doubles it")
          .number("material_scale", &S::material_scale, 0.01, 1e5, "m", "size of one material tile")
          .choice("specular", &S::blinn, std::vector<std::pair<std::string, bool>>{{"phong", false}, {"blinn", true}},
                  "specular model: Phong (reflection vector) or Blinn-Phong (half vector; the exponent is the layer's shininess × 4, so "
                  "highlights keep about the same size)");
  return schema;
}

const Schema<sequence::WindParams>& windSchema() {
  using S = sequence::WindParams;
  static const Schema<S> schema = Schema<S>()
                                 .number("speed", &S::speed, 0, 1, "texture units/s", "how fast the clouds drift")
                                 .number("period", &S::period, 1, 1e7, "s", "seconds between changes of direction")
                                 .number("spread", &S::spread, 0, 180, "degrees", "standard deviation of each change of direction")
                                 .number("direction", &S::start_angle, -360, 360, "degrees", "the first direction, from +X toward +Z");
  return schema;
}

const Schema<scene::SkySettings>& skySchema() {
  using S = scene::SkySettings;
  static const Schema<S> schema =
      Schema<S>()
          .choice("model", &S::model, std::vector<std::pair<std::string, S::Model>>{{"gradient", S::Model::kGradient}, {"physical", S::Model::kPhysical}},
                  "physical: the atmosphere's scattering (the scene's atmosphere section) for the sky, the sun's and the sky's light, in cd/m2; gradient: the report's baked gradient and the air-mass sun")
          .defaultDoc("`physical`")
          .asset("atmosphere", &S::atmosphere, {"atmosphere"}, "", "the physical model's atmosphere; default: the scene's atmosphere section (the asset atmosphere)")
          .defaultDoc("`atmosphere`")
          .number("airglow", &S::airglow, 15.0, 25.0, "mag/arcsec2", "the physical model's moonless night sky (airglow and unresolved stars), V band: 21.6 is 2.5e-4 cd/m2")
          .asset("dome", &S::dome, {"icosphere"}, "sky_dome", "the dome mesh")
          .asset("gradient", &S::gradient, {"sky_gradient"}, "", "the gradient model's sky colours by the sun's elevation (sky.model: gradient only)")
          .defaultDoc("`sky` (sky.model: gradient)")
          .asset("stars", &S::stars, {"star_field"}, "stars", "the night sky (a star_field with an equirect map)")
          .number("intensity", &S::intensity, 0, 1e6, "", "scale of the sky's light")
          .number("star_exposure", &S::star_exposure, 0, 1e9, "", "scale of the star map's radiance")
          .asset("clouds", &S::clouds, {"cloud_volume"}, "", "clouds on a plane, from a cloud volume; none without it")
          .number("cloud_height", &S::cloud_height, 10, 1e5, "m", "height of the cloud plane")
          .onlyWith("clouds")
          .number("cloud_scale", &S::cloud_scale, 1, 1e7, "m", "metres per volume tile")
          .onlyWith("clouds")
          .number("cloud_cover", &S::cloud_cover, 0, 1, "", "density where clouds begin")
          .onlyWith("clouds")
          .number("cloud_softness", &S::cloud_softness, 0.001, 1, "", "over how much density the clouds become opaque")
          .onlyWith("clouds")
          .number("cloud_period", &S::cloud_period, 1, 1e9, "s", "time for the volume's z (time) to loop once")
          .onlyWith("clouds")
          .optionalGroup("wind", &S::wind, windSchema(), "the report's Brownian wind (seeded by the scene seed): it moves the clouds, and its direction is the one the grass bends in and the water's normals scroll along");
  return schema;
}

const Schema<scene::GrassSettings>& grassSchema() {
  using S = scene::GrassSettings;
  static const Schema<S> schema =
      Schema<S>()
          .asset("texture", &S::texture, {"grass_blades"}, "grass", "the blade texture")
          .integer("quads", &S::quads, 1, 16, "", "quads per star object (1: single randomly turned quads)")
          .number("box", &S::box, 1, 10000, "m", "side of the square of grass around the camera (pushed forward by half its size along the view); grass stands on the finest LOD level, so keep `terrain.lod_distance` at least 2.2 × box (dusk render warns otherwise)")
          .number("density", &S::density, 0, 1000, "1/m²", "**the grass knob**: objects in the box = density × box²; the pass's time grows with it")
          .check([](const ConfigMap& map, S& g) {
            if (static_cast<double>(g.count()) > 4e6) {
              throw map.error("density", fmt::format("{} objects per m² in a {} m box make {:.0f} objects; at most 4000000", g.density, g.box,
                                                     g.density * g.box * g.box));
            }
          })
          .number("width", &S::width, 0.01, 100, "m", "width of one quad")
          .number("height", &S::height, 0.01, 100, "m", "height of one quad")
          .number("height_variation", &S::height_variation, 0, 0.95, "", "± fraction of the height")
          .number("color_variation", &S::color_variation, 0, 0.95, "", "± fraction of the brightness")
          .number("alpha_threshold", &S::alpha_threshold, 0.001, 1, "", "fragments below are discarded")
          .number("min_height", &S::min_height, -1e5, 1e5, "m", "lowest terrain height with grass")
          .defaultDoc("the terrain's grass layer")
          .number("max_height", &S::max_height, -1e5, 1e5, "m", "highest terrain height with grass")
          .defaultDoc("where snow starts")
          .check([](const ConfigMap& map, S& g) {
            if (g.min_height && g.max_height && *g.max_height <= *g.min_height) {
              throw map.error("max_height", fmt::format("{} m is not above min_height {} m", *g.max_height, *g.min_height));
            }
          })
          .number("max_slope", &S::max_slope, 0, 90, "degrees", "steepest slope with grass")
          .number("fade", &S::fade, 0, 1, "", "fraction of the half box over which the border thins out")
          .number("sway", &S::sway, 0, 100, "m", "waving at the top of a quad")
          .number("frequency", &S::frequency, 0, 100, "Hz", "waving frequency")
          .number("gust", &S::gust, 0, 100, "m", "extra sway in a gust")
          .number("gust_speed", &S::gust_speed, 0, 1000, "m/s", "gust fronts' speed downwind")
          .number("gust_length", &S::gust_length, 0.1, 1e5, "m", "distance between gust fronts");
  return schema;
}

const Schema<scene::WaterSettings>& waterSchema() {
  using S = scene::WaterSettings;
  static const Schema<S> schema =
      Schema<S>()
          .asset("normals", &S::normals, {"water_normals"}, "water", "the animated water normals")
          .number("level", &S::level, -1e5, 1e5, "m", "sea level")
          .number("reflection", &S::reflection, 0.05, 1, "", "**the water knob**: size of the planar reflection target as a fraction of the frame's (the reflection pass draws sky and terrain again)")
          .number("scale", &S::scale, 0.01, 1e5, "m", "metres per tile of the first normal layer (the second: 0.37 x)")
          .number("period", &S::period, 0.01, 1e7, "s", "seconds per loop of the normals' animation")
          .number("drift", &S::drift, 0, 1000, "m/s", "the layers' scrolling, along and across the wind")
          .number("strength", &S::strength, 0, 100, "", "normal strength (1: as baked)")
          .number("distortion", &S::distortion, 0, 1, "", "the reflection's offset by the normals (fraction of the screen)")
          .numbers("deep_color", &S::deep_color, 0, 1e3, "", "colour of deep water, scene-linear")
          .numbers("shallow_color", &S::shallow_color, 0, 1e3, "", "colour of shallow water, scene-linear")
          .number("shallow_depth", &S::shallow_depth, 0.01, 1e5, "m", "the tint's depth scale")
          .number("shore_fade", &S::shore_fade, 0.001, 1e5, "m", "depth over which the shoreline fades in")
          .number("glint", &S::glint, 0, 1e6, "", "the sun glint's intensity");
  return schema;
}

const Schema<Keyframe>& keyframeSchema() {
  using S = Keyframe;
  static const Schema<S> schema = Schema<S>()
                                 .integer("frame", &S::frame, 0, 100000, "", "the keyframe's frame number")
                                 .required()
                                 .numbers("position", &S::position, -1e7, 1e7, "m", "the camera's position")
                                 .required()
                                 .numbers("look_at", &S::look_at, -1e7, 1e7, "m", "the point it looks at")
                                 .required()
                                 .number("fov", &S::fov, 1, 170, "degrees", "horizontal field of view")
                                 .number("focus", &S::focus, kNearPlane, 1e6, "m", "focus distance at this keyframe (a rack focus)");
  return schema;
}

// The post stack: each item names its effect and sets that effect's parameters.
void readPost(const ConfigMap& r, RenderSettings& s, const ReadContext&) {
  if (!r.has("post")) return;
  std::vector<std::string> names;
  for (const post::PostEffectSpec& spec : post::postEffects()) names.push_back(spec.name);
  for (const ConfigMap& e : r.maps("post")) {
    post::PostEffectSettings effect;
    if (e.has("effect") && !e.isMap("effect") && e.string("effect") == "exposure") {
      throw e.error("effect", "exposure is the camera's now, not an effect: set render.exposure (stops, {ev100: N} or auto); the EXR stays absolute");
    }
    effect.name = e.choice("effect", names);
    for (const FieldSpec& param : post::findPostEffect(effect.name)->params) {
      const nlohmann::json v = readField(e, param, param.fallback);
      effect.params[param.key] = v.is_array() ? v.get<std::vector<double>>() : std::vector<double>{v.get<double>()};
    }
    e.finish();
    s.post.push_back(std::move(effect));
  }
}

FieldSpec postSpec() {
  FieldSpec f = fieldSpec("post", FieldType::kList, "",
                          "the post-process stack, applied in order after the samples are accumulated, before the EXR and the preview: each "
                          "`{effect: NAME, parameters...}` (below)");
  f.optional = true;
  FieldSpec effect = fieldSpec("effect", FieldType::kChoice, "", "the effect; its parameters are listed under Post effects");
  for (const post::PostEffectSpec& spec : post::postEffects()) effect.choices.push_back(spec.name);
  f.fields = {effect};
  return f;
}

// The timeline from frames and time: a frame per `step` for UTC, else `frames` between the hours.
void deriveTimeline(const ConfigMap& r, RenderSettings& s) {
  const TimeSettings& t = s.time;
  if (t.utc_start.empty()) {
    s.timeline = sequence::Timeline::day(t.start, t.end, s.frames);
    s.sun.model = light::SunSettings::Model::kOrbit;
    return;
  }
  const ConfigMap time = r.map("time");
  constexpr const char* kIso = "an ISO 8601 UTC time like 2026-06-21T04:00:00Z";
  const auto a = sequence::parseUtc(t.utc_start), b = sequence::parseUtc(t.utc_end);
  if (!a) throw time.error("utc_start", fmt::format("\"{}\" is not {}", t.utc_start, kIso));
  if (!b) throw time.error("utc_end", fmt::format("\"{}\" is not {}", t.utc_end, kIso));
  if (*b < *a) throw time.error("utc_end", fmt::format("{} is before utc_start {}", t.utc_end, t.utc_start));
  if (static_cast<double>(*b - *a) / *t.step >= 100000) throw time.error("step", "more than 100000 frames");
  s.timeline = sequence::Timeline::utc(t.utc_start, t.utc_end, *t.step, "time");
  if (r.has("frames") && s.frames != s.timeline.frames()) {
    throw r.error("frames", fmt::format("the UTC timeline has {} frames (utc_start to utc_end every {} s); remove frames or make it {}",
                                        s.timeline.frames(), *t.step, s.timeline.frames()));
  }
  s.frames = s.timeline.frames();
  s.sun.model = light::SunSettings::Model::kSpa;
}

// The camera path from the keyframes (and the rack focus rule).
void deriveCamera(const ConfigMap& r, RenderSettings& s) {
  std::vector<sequence::CameraKey> keys;
  for (const Keyframe& k : s.keyframes) {
    sequence::CameraKey ck;
    ck.time = static_cast<double>(k.frame);
    ck.position = k.position;
    ck.orientation = sequence::lookAt(k.position, k.look_at);
    ck.fov_deg = k.fov;
    ck.focus = k.focus.value_or(0.0);
    keys.push_back(ck);
  }
  const size_t focused = static_cast<size_t>(std::count_if(keys.begin(), keys.end(), [](const sequence::CameraKey& k) { return k.focus > 0; }));
  if (focused != 0 && focused != keys.size()) throw r.error("camera", "give focus on every keyframe (a rack focus) or on none");
  if (focused != 0 && s.lens.f_stop <= 0) throw r.error("camera", "keyframe focus needs depth_of_field (an f_stop)");
  try {
    s.camera = sequence::CameraPath(keys).keys();
  } catch (const std::invalid_argument& e) {
    throw r.error("camera", e.what());
  }
}

}  // namespace

const Schema<RenderSettings>& renderSchema() {
  using S = RenderSettings;
  static const Schema<S> schema =
      Schema<S>()
          .custom(countOf(fieldSpec("resolution", FieldType::kNumbers, "pixels", "width and height", kMinResolution, kMaxResolution), 2),
                  [](const S& r) { return nlohmann::json::array({r.width, r.height}); },
                  Schema<S>::Setter([](S& r, const nlohmann::json& j) {
                    r.width = j.at(0).get<int>();
                    r.height = j.at(1).get<int>();
                  }))
          .whole()
          .integer("samples", &S::samples, 1, 256, "", "renders per frame, averaged with sub-pixel jitter in a float target; `--samples` overrides")
          .optionalGroup("motion_blur", &S::shutter, shutterSchema(), "exact motion blur over the frame's samples", ShutterSettings{0.5, ShutterSettings::Position::kCenter})
          .boolean("motion_vectors", &S::motion_vectors,
                   "write screen-space motion vectors as `forward.u`, `forward.v`, `backward.u`, `backward.v` (Nuke's motion channels: pixels to "
                   "the next and previous frame, y up; camera motion, from the frame's pinhole depth)")
          .choice("aov_names", &S::blender_aov_names, std::vector<std::pair<std::string, bool>>{{"nuke", false}, {"blender", true}},
                  "channel names of the EXR frames: `R, G, B, A, Z` and Nuke's `forward.u/v`, `backward.u/v` motion channels; or Blender's "
                  "multilayer names `ViewLayer.Combined.R/G/B/A`, `ViewLayer.Depth.Z`, `ViewLayer.Vector.X/Y/Z/W` (xy: the motion from the "
                  "previous frame, zw: to the next)")
          .custom(postSpec(), [](const S&) { return nlohmann::json(); }, Schema<S>::Reader(readPost))
          .optionalGroup("depth_of_field", &S::lens, lensSchema(), "a thin lens over the frame's samples", LensSettings{2.8, 10, 36, 0, 0})
          .integer("frames", &S::frames, 1, 100000, "",
                   "frames of the sequence (day timelines; a UTC timeline's follow from it, `frames` may only repeat that count)")
          .optionalGroup("time", &S::time, timeSchema(), "the timeline: local solar hours, or UTC instants")
          .check(deriveTimeline)
          .custom(fieldSpec("output", FieldType::kString, "", "EXR frames; a run of `#` or `%04d` is the frame number"),
                  [](const S& r) { return nlohmann::json(r.output.prefix + "####" + r.output.suffix); },
                  Schema<S>::Reader([](const ConfigMap& map, S& r, const ReadContext&) {
                    r.output = patternAt(map, "output", map.string("output", "renders/island.####.exr"));
                  }))
          .custom(fieldSpec("preview", FieldType::kString, "", "PNG (or JPEG) previews through OpenColorIO"), [](const S&) { return nlohmann::json(); },
                  Schema<S>::Reader([](const ConfigMap& map, S& r, const ReadContext&) {
                    if (map.has("preview")) r.preview = patternAt(map, "preview", map.string("preview"));
                  }))
          .optional()
          .string("view", &S::view, "the OpenColorIO view of the previews (configs/ocio/config.ocio: `ACES 1.0 - SDR Video` or `Un-tone-mapped`)")
          .custom(exposureSpec(), [](const S& r) { return nlohmann::json(r.exposure.stops); },
                  Schema<S>::Reader([](const ConfigMap& map, S& r, const ReadContext&) { r.exposure = readExposure(map); }))
          .optionalGroup("sun", &S::sun, sunSchema(), "the sun: a daily orbit for day timelines, NREL SPA for UTC ones")
          .group("terrain", &S::terrain, terrainSchema(), "the terrain")
          .group("sky", &S::sky, skySchema(), "the sky dome")
          .optionalGroup("grass", &S::grass, grassSchema(), "waving grass around the camera (none without this key)")
          .optionalGroup("water", &S::water, waterSchema(), "a calm ocean to the horizon (none without this key)")
          .list("camera", &S::keyframes, keyframeSchema(), "keyframes (metres, degrees, Y up), at least 2: Catmull-Rom positions, slerped orientations, linear fov and focus (`focus`: on every key or none, with depth_of_field); frames may be fractional in between (motion-blur samples)")
          .check(deriveCamera);
  return schema;
}

bake::SceneSection renderSection() {
  bake::SceneSection section;
  section.key = "render";
  section.doc = "what `dusk render` draws and writes";
  section.fields = renderSchema().specs();
  section.markdown = R"(### Post effects (`render.post`)

Each effect is one or more full-screen fragment shaders under `shaders/post/`, run with ping-pong
targets. As in the report, a shader gets `depth` (the frame's depth, from its pinhole sample),
`image0` (its pass's input), `image1` (the effect's input), `finalImage0` (the previous frame's final
image), `time` (scene seconds), `resolution`, `near_far` and each parameter by name, when it declares them.
Effects marked frame-dependent read the previous frame: such a sequence renders in order in one run,
and a frame range (or `--resume`) starts them afresh (dusk render warns).
)";
  nlohmann::json effects = nlohmann::json::array();
  for (const post::PostEffectSpec& e : post::postEffects()) {
    std::string summary = e.summary;
    if (!summary.empty()) summary[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(summary[0])));
    section.markdown += fmt::format("\n#### `{}`\n\n{}.\n\n| key | type | default | unit | meaning |\n|---|---|---|---|---|\n{}", e.name, summary,
                                    markdownRows(e.params));
    nlohmann::json item = jsonSchema(e.params);
    item["properties"]["effect"] = {{"const", e.name}, {"description", e.summary}};
    item["required"] = {"effect"};
    effects.push_back(item);
  }
  section.json_schema = jsonSchema(section.fields);
  section.json_schema["description"] = section.doc;
  section.json_schema["properties"]["post"]["items"] = {{"oneOf", effects}};
  section.json_schema["properties"]["exposure"] = exposureJsonSchema();
  return section;
}

RenderSettings readRenderSettings(const ConfigDocument& doc, const bake::BakeScene& scene) {
  ConfigMap root = ConfigMap::root(doc);
  ConfigMap r = root.map("render");
  RenderSettings s;
  s.sky.wind.seed = static_cast<uint64_t>(scene.seed);
  ReadContext ctx;
  ctx.asset = [&scene](const ConfigMap& map, const std::string& key, const std::string& name, const std::vector<std::string>& generators) {
    std::vector<std::string> names;
    for (const bake::AssetRequest& a : scene.assets) {
      names.push_back(a.name);
      if (a.name != name) continue;
      if (std::find(generators.begin(), generators.end(), a.generator->name) == generators.end()) {
        throw map.error(key, fmt::format("asset {} is made by {}; expected an asset made by {}", name, a.generator->name, fmt::join(generators, " or ")));
      }
      return;
    }
    std::string message = fmt::format("no asset \"{}\" in the scene's bake section", name);
    if (auto guess = closestMatch(name, names)) message += fmt::format(" (did you mean \"{}\"?)", *guess);
    throw map.error(key, message);
  };
  renderSchema().read(r, s, ctx);
  const bool physical = s.sky.model == scene::SkySettings::Model::kPhysical;
  if (physical && !s.sky.gradient.empty()) {
    throw r.map("sky").error("gradient", "the gradient is the gradient model's: set sky.model: gradient, or remove sky.gradient for the physical sky");
  }
  if (!physical && s.sky.gradient.empty()) {
    s.sky.gradient = "sky";
    ctx.asset(r.map("sky"), "model", s.sky.gradient, {"sky_gradient"});
  }
  // The physical sky's frames are in cd/m2: a camera that is not told otherwise meters them.
  if (physical && !r.has("exposure")) s.exposure.mode = ExposureSettings::Mode::kAuto;
  if (s.exposure.mode == ExposureSettings::Mode::kAuto && s.sky.model != scene::SkySettings::Model::kPhysical) {
    throw r.error("exposure", "auto exposure meters the physical sky: set sky.model: physical (or give stops or {ev100: N})");
  }
  if (s.sky.model == scene::SkySettings::Model::kPhysical && s.sky.atmosphere.empty()) {
    s.sky.atmosphere = bake::kAtmosphereAsset;
    ctx.asset(r.map("sky"), "model", s.sky.atmosphere, {"atmosphere"});
  }
  r.finish();
  return s;
}

bool wantsAtmosphere(const ConfigDocument& doc) {
  // A peek before the scene is read (readRenderSettings reports any problem with these keys).
  try {
    const ConfigMap root = ConfigMap::root(doc);
    if (!root.has("render")) return false;
    const ConfigMap r = root.map("render");
    if (!r.has("sky")) return true;  // the default sky is physical
    const ConfigMap sky = r.map("sky");
    return (!sky.has("model") || sky.string("model") == "physical") && !sky.has("atmosphere");
  } catch (const Error&) {
    return false;
  }
}

}  // namespace dusk::render
