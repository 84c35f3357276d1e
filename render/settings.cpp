#include "dusk/render/settings.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <stdexcept>

namespace dusk::render {

namespace {

std::string assetOf(const ConfigMap& map, const char* key, const bake::BakeScene& scene, const std::vector<std::string>& generators,
                    const std::string& fallback) {
  std::string name = map.string(key, fallback);
  std::vector<std::string> names;
  for (const bake::AssetRequest& a : scene.assets) {
    names.push_back(a.name);
    if (a.name == name) {
      if (std::find(generators.begin(), generators.end(), a.generator->name) == generators.end()) {
        throw map.error(key, fmt::format("asset {} is made by {}; expected an asset made by {}", name, a.generator->name, fmt::join(generators, " or ")));
      }
      return name;
    }
  }
  std::string message = fmt::format("no asset \"{}\" in the scene's bake section", name);
  if (auto guess = closestMatch(name, names)) message += fmt::format(" (did you mean \"{}\"?)", *guess);
  throw map.error(key, message);
}

glm::dvec3 vec3(const ConfigMap& map, const char* key, double lo, double hi) {
  auto v = map.numbers(key, 3, lo, hi);
  return {v[0], v[1], v[2]};
}

FramePattern pattern(const ConfigMap& map, const char* key, std::optional<std::string> fallback) {
  std::string text = map.string(key, std::move(fallback));
  auto p = parseFramePattern(text);
  if (!p) throw map.error(key, fmt::format("\"{}\" has no frame number: use a run of # or %04d, e.g. renders/island.####.exr", text));
  return *p;
}

}  // namespace

RenderSettings readRenderSettings(const ConfigDocument& doc, const bake::BakeScene& scene) {
  ConfigMap root = ConfigMap::root(doc);
  ConfigMap r = root.map("render");
  RenderSettings s;
  auto res = r.numbers("resolution", 2, 16, 16384, std::vector<double>{960, 540});
  if (res[0] != std::floor(res[0]) || res[1] != std::floor(res[1])) throw r.error("resolution", "expected whole pixels");
  s.width = static_cast<int>(res[0]);
  s.height = static_cast<int>(res[1]);
  s.samples = static_cast<int>(r.integer("samples", 1, 256, 1));
  if (auto mb = r.optionalMap("motion_blur")) {
    if (mb->has("shutter") && mb->has("shutter_angle")) throw mb->error("shutter_angle", "give shutter (frames) or shutter_angle (degrees), not both");
    s.shutter.shutter = mb->has("shutter_angle") ? mb->number("shutter_angle", 0, 360) / 360.0 : mb->number("shutter", 0, 1, 0.5);
    const std::string position = mb->choice("position", {"start", "center", "end"}, "center");
    s.shutter.position = position == "start" ? sequence::ShutterSettings::Position::kStart
                         : position == "end" ? sequence::ShutterSettings::Position::kEnd
                                             : sequence::ShutterSettings::Position::kCenter;
    mb->finish();
  }
  s.motion_vectors = r.boolean("motion_vectors", false);
  s.blender_aov_names = r.choice("aov_names", {"nuke", "blender"}, "nuke") == "blender";
  if (r.has("post")) {
    std::vector<std::string> names;
    for (const post::PostEffectSpec& spec : post::postEffects()) names.push_back(spec.name);
    for (const ConfigMap& e : r.maps("post")) {
      post::PostEffectSettings effect;
      effect.name = e.choice("effect", names);
      for (const post::PostParam& param : post::findPostEffect(effect.name)->params) {
        effect.params[param.name] = param.count == 1 ? std::vector<double>{e.number(param.name, param.lo, param.hi, param.fallback[0])}
                                                     : e.numbers(param.name, static_cast<size_t>(param.count), param.lo, param.hi, param.fallback);
      }
      e.finish();
      s.post.push_back(std::move(effect));
    }
  }
  if (auto dof = r.optionalMap("depth_of_field")) {
    s.lens.f_stop = dof->number("f_stop", 0.1, 1000, 2.8);
    s.lens.focus_distance = dof->number("focus_distance", kNearPlane, 1e6, s.lens.focus_distance);
    s.lens.sensor_width = dof->number("sensor_width", 1, 1000, s.lens.sensor_width);
    s.lens.blades = static_cast<int>(dof->integer("blades", 0, 64, 0));
    if (s.lens.blades == 1 || s.lens.blades == 2) throw dof->error("blades", "0 (a round aperture) or 3 and more");
    s.lens.rotation_deg = dof->number("blade_rotation", -360, 360, 0);
    dof->finish();
  }
  bool utc = false;
  {
    const std::optional<ConfigMap> t = r.optionalMap("time");
    if (t && t->has("utc_start")) {
      utc = true;
      for (const char* key : {"start", "end"}) {
        if (t->has(key)) throw t->error(key, "a UTC timeline takes utc_start, utc_end and step; start and end are local solar hours");
      }
      const std::string start = t->string("utc_start"), end = t->string("utc_end");
      const double step = t->number("step", 0.001, 1e9);
      constexpr const char* kIso = "an ISO 8601 UTC time like 2026-06-21T04:00:00Z";
      const auto a = sequence::parseUtc(start), b = sequence::parseUtc(end);
      if (!a) throw t->error("utc_start", fmt::format("\"{}\" is not {}", start, kIso));
      if (!b) throw t->error("utc_end", fmt::format("\"{}\" is not {}", end, kIso));
      if (*b < *a) throw t->error("utc_end", fmt::format("{} is before utc_start {}", end, start));
      if (static_cast<double>(*b - *a) / step >= 100000) throw t->error("step", "more than 100000 frames");
      s.timeline = sequence::Timeline::utc(start, end, step, "time");
      if (r.has("frames") && r.integer("frames", 1, 100000) != s.timeline.frames()) {
        throw r.error("frames", fmt::format("the UTC timeline has {} frames (utc_start to utc_end every {} s); remove frames or make it {}",
                                            s.timeline.frames(), step, s.timeline.frames()));
      }
    } else {
      const int frames = static_cast<int>(r.integer("frames", 1, 100000, 48));
      double start = 5.5, end = 21.0;
      if (t) {
        start = t->number("start", 0, 24, start);
        end = t->number("end", 0, 48, end);
      }
      s.timeline = sequence::Timeline::day(start, end, frames);
    }
    if (t) t->finish();
  }
  s.output = pattern(r, "output", std::string("renders/island.####.exr"));
  if (r.has("preview")) s.preview = pattern(r, "preview", std::nullopt);
  s.view = r.string("view", "ACES 1.0 - SDR Video");
  s.exposure = r.number("exposure", -20, 20, 0.0);
  s.sun.model = utc ? light::SunSettings::Model::kSpa : light::SunSettings::Model::kOrbit;
  if (auto sun = r.optionalMap("sun")) {
    if (sun->has("model")) {
      const bool spa = sun->choice("model", {"orbit", "spa"}) == "spa";
      if (spa && !utc) throw sun->error("model", "the spa model needs a UTC timeline: time: {utc_start: ..., utc_end: ..., step: ...}");
      if (!spa && utc) throw sun->error("model", "a UTC timeline uses the real sun: model spa (orbit takes local solar hours, time: {start, end})");
    }
    if (utc) {
      for (const char* key : {"declination"}) {
        if (sun->has(key)) throw sun->error(key, "only for model orbit; the spa sun's declination follows from the date");
      }
      astro::Observer& o = s.sun.observer;
      o.latitude_deg = sun->number("latitude", -90, 90, 35.0);
      o.longitude_deg = sun->number("longitude", -180, 180, 0.0);
      o.elevation_m = sun->number("elevation", -6500000, 1e7, 0.0);
      o.pressure_mbar = sun->number("pressure", 0, 5000, o.pressure_mbar);
      o.temperature_c = sun->number("temperature", -272.99, 6000, o.temperature_c);
      if (sun->has("delta_t")) s.sun.delta_t = sun->number("delta_t", -8000, 8000);
    } else {
      for (const char* key : {"longitude", "elevation", "pressure", "temperature", "delta_t"}) {
        if (sun->has(key)) throw sun->error(key, "only for model spa, with a UTC timeline");
      }
      s.sun.orbit.latitude_deg = sun->number("latitude", -90, 90, s.sun.orbit.latitude_deg);
      s.sun.orbit.declination_deg = sun->number("declination", -23.44, 23.44, s.sun.orbit.declination_deg);
    }
    s.sun.light.intensity = sun->number("intensity", 0, 1e6, s.sun.light.intensity);
    s.sun.light.ambient = sun->number("ambient", 0, 1e6, s.sun.light.ambient);
    sun->finish();
  }
  ConfigMap terrain = r.map("terrain");
  s.heightmap = assetOf(terrain, "heightmap", scene, {"island_heightmap", "heightmap_file"}, "island");
  s.normal_map = assetOf(terrain, "normal_map", scene, {"normal_map"}, "island_normals");
  s.materials = assetOf(terrain, "materials", scene, {"terrain_materials"}, "materials");
  s.stride = static_cast<int>(terrain.integer("stride", 1, 64, 2));
  s.grid = static_cast<int>(terrain.integer("grid", 4, 256, 32));
  if (s.grid % 4 != 0) throw terrain.error("grid", fmt::format("expected a multiple of 4 (patches split into quadrants), got {}", s.grid));
  s.lod_distance = terrain.number("lod_distance", 1, 1e7, 300);
  s.material_scale = terrain.number("material_scale", 0.01, 1e5, 24);
  s.blinn = terrain.choice("specular", {"phong", "blinn"}, "phong") == "blinn";
  terrain.finish();
  ConfigMap sky = r.map("sky");
  s.dome = assetOf(sky, "dome", scene, {"icosphere"}, "sky_dome");
  s.gradient = assetOf(sky, "gradient", scene, {"sky_gradient"}, "sky");
  s.stars = assetOf(sky, "stars", scene, {"star_field"}, "stars");
  s.sky_intensity = sky.number("intensity", 0, 1e6, 1.0);
  s.star_exposure = sky.number("star_exposure", 0, 1e9, 300);
  if (sky.has("clouds")) {
    s.clouds = assetOf(sky, "clouds", scene, {"cloud_volume"}, "");
    s.cloud_height = sky.number("cloud_height", 10, 1e5, s.cloud_height);
    s.cloud_scale = sky.number("cloud_scale", 1, 1e7, s.cloud_scale);
    s.cloud_cover = sky.number("cloud_cover", 0, 1, s.cloud_cover);
    s.cloud_softness = sky.number("cloud_softness", 0.001, 1, s.cloud_softness);
    s.cloud_period = sky.number("cloud_period", 1, 1e9, s.cloud_period);
  }
  s.wind.seed = static_cast<uint64_t>(scene.seed);
  if (auto wind = sky.optionalMap("wind")) {
    s.wind.speed = wind->number("speed", 0, 1, s.wind.speed);
    s.wind.period = wind->number("period", 1, 1e7, s.wind.period);
    s.wind.spread = wind->number("spread", 0, 180, s.wind.spread);
    s.wind.start_angle = wind->number("direction", -360, 360, s.wind.start_angle);
    wind->finish();
  }
  sky.finish();
  if (auto grass = r.optionalMap("grass")) {
    scene::GrassSettings& g = s.grass;
    g.texture = assetOf(*grass, "texture", scene, {"grass_blades"}, "grass");
    g.quads = static_cast<int>(grass->integer("quads", 1, 16, g.quads));
    g.box = grass->number("box", 1, 10000, g.box);
    g.density = grass->number("density", 0, 1000, g.density);
    if (static_cast<double>(g.count()) > 4e6) {
      throw grass->error("density", fmt::format("{} objects per m² in a {} m box make {:.0f} objects; at most 4000000", g.density, g.box,
                                                g.density * g.box * g.box));
    }
    g.width = grass->number("width", 0.01, 100, g.width);
    g.height = grass->number("height", 0.01, 100, g.height);
    g.height_variation = grass->number("height_variation", 0, 0.95, g.height_variation);
    g.color_variation = grass->number("color_variation", 0, 0.95, g.color_variation);
    g.alpha_threshold = grass->number("alpha_threshold", 0.001, 1, g.alpha_threshold);
    if (grass->has("min_height")) g.min_height = grass->number("min_height", -1e5, 1e5);
    if (grass->has("max_height")) g.max_height = grass->number("max_height", -1e5, 1e5);
    if (g.min_height && g.max_height && *g.max_height <= *g.min_height) {
      throw grass->error("max_height", fmt::format("{} m is not above min_height {} m", *g.max_height, *g.min_height));
    }
    g.max_slope = grass->number("max_slope", 0, 90, g.max_slope);
    g.fade = grass->number("fade", 0, 1, g.fade);
    g.sway = grass->number("sway", 0, 100, g.sway);
    g.frequency = grass->number("frequency", 0, 100, g.frequency);
    g.gust = grass->number("gust", 0, 100, g.gust);
    g.gust_speed = grass->number("gust_speed", 0, 1000, g.gust_speed);
    g.gust_length = grass->number("gust_length", 0.1, 1e5, g.gust_length);
    grass->finish();
  }
  if (auto water = r.optionalMap("water")) {
    scene::WaterSettings& w = s.water;
    w.normals = assetOf(*water, "normals", scene, {"water_normals"}, "water");
    w.level = water->number("level", -1e5, 1e5, w.level);
    w.reflection = water->number("reflection", 0.05, 1, w.reflection);
    w.scale = water->number("scale", 0.01, 1e5, w.scale);
    w.period = water->number("period", 0.01, 1e7, w.period);
    w.drift = water->number("drift", 0, 1000, w.drift);
    w.strength = water->number("strength", 0, 100, w.strength);
    w.distortion = water->number("distortion", 0, 1, w.distortion);
    if (water->has("deep_color")) w.deep_color = vec3(*water, "deep_color", 0, 1e3);
    if (water->has("shallow_color")) w.shallow_color = vec3(*water, "shallow_color", 0, 1e3);
    w.shallow_depth = water->number("shallow_depth", 0.01, 1e5, w.shallow_depth);
    w.shore_fade = water->number("shore_fade", 0.001, 1e5, w.shore_fade);
    w.glint = water->number("glint", 0, 1e6, w.glint);
    water->finish();
  }
  std::vector<sequence::CameraKey> keys;
  for (const ConfigMap& k : r.maps("camera")) {
    sequence::CameraKey ck;
    ck.time = static_cast<double>(k.integer("frame", 0, 100000));
    ck.position = vec3(k, "position", -1e7, 1e7);
    ck.orientation = sequence::lookAt(ck.position, vec3(k, "look_at", -1e7, 1e7));
    ck.fov_deg = k.number("fov", 1, 170, 50);
    if (k.has("focus")) ck.focus = k.number("focus", kNearPlane, 1e6);
    k.finish();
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
  r.finish();
  return s;
}

}  // namespace dusk::render
