// The render section's reader (dusk/render/settings.h): defaults, every group, the cross-key
// rules, and agreement with its own schema (docs and JSON Schema come from the same declarations).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dusk/error.h"
#include "dusk/render/settings.h"

namespace dusk::render {
namespace {

using ::testing::HasSubstr;

constexpr const char* kBake = R"(bake:
  island: {generator: island_heightmap, size: 64}
  island_normals: {generator: normal_map, heightmap: island}
  materials: {generator: terrain_materials, size: 64}
  sky_dome: {generator: icosphere, level: 1}
  sky: {generator: sky_gradient}
  stars: {generator: star_field, size: 16, equirect_width: 16}
  clouds: {generator: cloud_volume, method: report, size: 8, cells: 8, layers: 1}
  grass: {generator: grass_blades}
  water: {generator: water_normals, size: 16}
)";
constexpr const char* kCamera = "  camera:\n    - {frame: 0, position: [0, 10, 0], look_at: [1, 10, 0]}\n    - {frame: 9, position: [5, 10, 0], look_at: [6, 10, 0]}\n";

RenderSettings read(const std::string& render) {
  const ConfigDocument doc = loadConfigString(std::string(kBake) + "render:\n" + render + kCamera, "scene.yaml");
  return readRenderSettings(doc, bake::readBakeScene(doc, {"render"}, wantsAtmosphere(doc)));
}

std::string errorOf(const std::string& render) {
  try {
    read(render);
  } catch (const Error& e) {
    EXPECT_EQ(e.exitCode(), ExitCode::kUsage);
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << render;
  return "";
}

constexpr const char* kGroups = "  terrain: {}\n  sky: {}\n";

TEST(RenderSettings, DefaultsAreTheStructs) {
  const RenderSettings s = read(kGroups);
  const RenderSettings d;
  EXPECT_EQ(s.width, d.width);
  EXPECT_EQ(s.height, d.height);
  EXPECT_EQ(s.timeline.frames(), 48);
  EXPECT_EQ(s.shutter.shutter, 0.0);  // no motion blur
  EXPECT_EQ(s.lens.f_stop, 0.0);      // a pinhole
  EXPECT_EQ(s.terrain.heightmap, "island");
  EXPECT_EQ(s.terrain.grid, 32);
  EXPECT_EQ(s.sky.dome, "sky_dome");
  EXPECT_TRUE(s.sky.clouds.empty());
  EXPECT_TRUE(s.grass.texture.empty());
  EXPECT_TRUE(s.water.normals.empty());
  EXPECT_EQ(s.view, "ACES 1.0 - SDR Video");
  EXPECT_EQ(s.sun.model, light::SunSettings::Model::kOrbit);
  EXPECT_EQ(s.sun.orbit.latitude_deg, 35.0);
  ASSERT_EQ(s.camera.size(), 2u);
  EXPECT_EQ(s.camera[1].time, 9.0);
  EXPECT_EQ(s.camera[0].fov_deg, 50.0);
  EXPECT_EQ(s.sky.wind.seed, 1u);  // the scene seed
}

TEST(RenderSettings, ReadsEveryGroup) {
  const RenderSettings s = read(std::string(kGroups) +
                                "  resolution: [320, 180]\n  samples: 4\n  motion_blur: {shutter_angle: 90, position: start}\n"
                                "  depth_of_field: {f_stop: 4, blades: 6}\n  frames: 3\n  time: {start: 6, end: 7}\n"
                                "  preview: out/p.####.png\n  exposure: 1\n  aov_names: blender\n  motion_vectors: true\n"
                                "  post: [{effect: glow, radius: 4}, {effect: underwater}]\n"
                                "  sun: {latitude: 50, declination: 20, intensity: 2}\n  grass: {density: 2}\n  water: {level: 1.5, deep_color: [0, 0, 1]}\n");
  EXPECT_EQ(s.width, 320);
  EXPECT_EQ(s.samples, 4);
  EXPECT_DOUBLE_EQ(s.shutter.shutter, 0.25);
  EXPECT_EQ(s.shutter.position, sequence::ShutterSettings::Position::kStart);
  EXPECT_EQ(s.lens.f_stop, 4.0);
  EXPECT_EQ(s.lens.focus_distance, 10.0);  // depth_of_field's default once it is on
  EXPECT_EQ(s.lens.blades, 6);
  EXPECT_EQ(s.timeline.frames(), 3);
  ASSERT_TRUE(s.preview.has_value());
  EXPECT_EQ(s.preview->name(7), "out/p.0007.png");
  EXPECT_TRUE(s.blender_aov_names);
  EXPECT_TRUE(s.motion_vectors);
  ASSERT_EQ(s.post.size(), 2u);
  EXPECT_EQ(s.post[0].params.at("radius"), std::vector<double>{4.0});
  EXPECT_EQ(s.post[0].params.at("strength"), std::vector<double>{0.3});  // the effect's default
  EXPECT_EQ(s.post[1].params.at("color").size(), 3u);
  EXPECT_EQ(s.sun.orbit.latitude_deg, 50.0);
  EXPECT_EQ(s.sun.orbit.declination_deg, 20.0);
  EXPECT_EQ(s.sun.light.intensity, 2.0);
  EXPECT_EQ(s.grass.texture, "grass");  // present: the default asset
  EXPECT_EQ(s.grass.density, 2.0);
  EXPECT_EQ(s.water.normals, "water");
  EXPECT_EQ(s.water.level, 1.5);
  EXPECT_EQ(s.water.deep_color, glm::dvec3(0, 0, 1));
  EXPECT_EQ(s.water.shallow_color, scene::WaterSettings{}.shallow_color);
}

TEST(RenderSettings, UtcTimelinesUseTheRealSun) {
  const RenderSettings s =
      read(std::string(kGroups) + "  time: {utc_start: 2026-06-21T04:00:00Z, utc_end: 2026-06-21T05:00:00Z, step: 1200}\n"
                                  "  sun: {latitude: 38, longitude: 23.7, delta_t: 69}\n");
  EXPECT_EQ(s.timeline.frames(), 4);
  EXPECT_EQ(s.sun.model, light::SunSettings::Model::kSpa);
  EXPECT_EQ(s.sun.observer.latitude_deg, 38.0);
  EXPECT_EQ(s.sun.observer.longitude_deg, 23.7);
  EXPECT_EQ(s.sun.delta_t, 69.0);
}

// The camera's exposure: stops, EV100, or auto (physical sky only, and its default); the physical
// sky is the default and brings the scene's atmosphere asset with it; the gradient model its gradient.
TEST(RenderSettings, ExposureAndThePhysicalSky) {
  const RenderSettings d = read(kGroups);
  EXPECT_EQ(d.sky.model, scene::SkySettings::Model::kPhysical);
  EXPECT_EQ(d.sky.atmosphere, "atmosphere");
  EXPECT_EQ(d.sky.gradient, "");
  EXPECT_EQ(d.exposure.mode, ExposureSettings::Mode::kAuto);
  const std::string gradient = "  terrain: {}\n  sky: {model: gradient}\n";
  const RenderSettings g = read(gradient);
  EXPECT_EQ(g.exposure.mode, ExposureSettings::Mode::kStops);
  EXPECT_EQ(g.sky.gradient, "sky");
  EXPECT_THAT(errorOf("  terrain: {}\n  sky: {gradient: sky}\n"), HasSubstr("render.sky.gradient: the gradient is the gradient model's"));
  EXPECT_EQ(read(std::string(kGroups) + "  exposure: -1.5\n").exposure.stops, -1.5);
  const RenderSettings ev = read(std::string(kGroups) + "  exposure: {ev100: 14}\n");
  EXPECT_EQ(ev.exposure.mode, ExposureSettings::Mode::kEv100);
  EXPECT_EQ(ev.exposure.ev100, 14.0);
  const std::string physical = "  terrain: {}\n  sky: {model: physical}\n";
  const RenderSettings a = read(physical + "  exposure: auto\n");
  EXPECT_EQ(a.exposure.mode, ExposureSettings::Mode::kAuto);
  EXPECT_EQ(a.exposure.compensation, 1.0);
  EXPECT_EQ(a.exposure.min_ev100, -10.0);
  EXPECT_EQ(a.sky.atmosphere, "atmosphere");
  const RenderSettings b = read(physical + "  exposure: {auto: true, compensation: -0.5, min_ev100: -3}\n");
  EXPECT_EQ(b.exposure.compensation, -0.5);
  EXPECT_EQ(b.exposure.min_ev100, -3.0);
  EXPECT_THAT(errorOf(gradient + "  exposure: auto\n"), HasSubstr("render.exposure: auto exposure meters the physical sky"));
  EXPECT_THAT(errorOf(std::string(kGroups) + "  exposure: bright\n"), HasSubstr("render.exposure: expected a number of stops in -20..20, auto"));
  EXPECT_THAT(errorOf(std::string(kGroups) + "  exposure: 25\n"), HasSubstr("render.exposure: expected a number of stops in -20..20"));
  EXPECT_THAT(errorOf(std::string(kGroups) + "  exposure: {ev100: 40}\n"), HasSubstr("render.exposure.ev100: expected a finite number in -20..30, got 40"));
  EXPECT_THAT(errorOf(physical + "  exposure: {auto: true, compensaton: 1}\n"), HasSubstr("render.exposure.compensaton: unknown key"));
  EXPECT_THAT(errorOf(physical + "  exposure: {auto: false}\n"), HasSubstr("render.exposure.auto: expected auto: true"));
  EXPECT_THAT(errorOf("  terrain: {}\n  sky: {model: physical, atmosphere: stars}\n"),
              HasSubstr("render.sky.atmosphere: asset stars is made by star_field; expected an asset made by atmosphere"));
  // EV100 and the previews' scale (Lagarde and de Rousiers): EV100 15 saturates at 1.2 x 2^15 cd/m2;
  // a reflected reading of 12.5 / 100 cd/m2 is EV100 0.
  EXPECT_DOUBLE_EQ(exposureScale(15.0), 1.0 / (1.2 * 32768.0));
  EXPECT_DOUBLE_EQ(ev100OfLuminance(0.125), 0.0);
  EXPECT_DOUBLE_EQ(ev100OfLuminance(4096.0), 15.0);
}

// Auto exposure's smoothing: a local quadratic keeps ramps and bends exactly (a sunset's EV falls
// ever faster; a weighted mean would pull it toward the night), and halves a frame-to-frame jitter.
TEST(RenderSettings, AutoExposureSmoothingKeepsRampsAndDampsJitter) {
  const auto ramp = [](double t) { return 15.0 - 0.5 * t; };
  const auto bend = [](double t) { return 15.0 - 0.05 * t * t; };
  for (double sigma : {0.5, 1.5, 3.0}) {
    EXPECT_NEAR(smoothedReading(ramp, 7, sigma), ramp(7), 1e-9) << sigma;
    EXPECT_NEAR(smoothedReading(bend, 7, sigma), bend(7), 1e-9) << sigma;
  }
  const auto jitter = [&](double t) { return ramp(t) + (static_cast<int>(t) % 2 == 0 ? 0.5 : -0.5); };
  EXPECT_EQ(smoothedReading(jitter, 8, 0.0), jitter(8));
  EXPECT_LT(std::abs(smoothedReading(jitter, 8, 1.5) - ramp(8)), 0.25);
  // The soft floor: the reading well above the limit, the limit well below it, smooth between.
  EXPECT_NEAR(heldEv100(12.0, -8.0), 12.0, 1e-5);
  EXPECT_NEAR(heldEv100(-20.0, -8.0), -8.0, 1e-3);
  EXPECT_NEAR(heldEv100(-8.0, -8.0), -7.0, 1e-12);
  const std::string physical = "  terrain: {}\n  sky: {}\n";
  EXPECT_EQ(read(physical + "  exposure: {auto: true, smoothing: 0}\n").exposure.smoothing, 0.0);
  EXPECT_EQ(read(physical).exposure.smoothing, 0.5);
  EXPECT_THAT(errorOf(physical + "  exposure: {auto: true, smoothing: 9}\n"), HasSubstr("render.exposure.smoothing: expected a finite number in 0..8, got 9"));
}

TEST(RenderSettings, CrossKeyRules) {
  const std::string g = kGroups;
  EXPECT_THAT(errorOf(g + "  resolution: [320.5, 180]\n"), HasSubstr("render.resolution: expected whole pixels"));
  EXPECT_THAT(errorOf(g + "  motion_blur: {shutter: 0.5, shutter_angle: 90}\n"), HasSubstr("render.motion_blur.shutter_angle: give shutter"));
  EXPECT_THAT(errorOf(g + "  depth_of_field: {blades: 2}\n"), HasSubstr("render.depth_of_field.blades: 0 (a round aperture) or 3 and more"));
  EXPECT_THAT(errorOf("  terrain: {grid: 30}\n  sky: {}\n"), HasSubstr("render.terrain.grid: expected a multiple of 4"));
  EXPECT_THAT(errorOf("  terrain: {heightmap: iland}\n  sky: {}\n"),
              HasSubstr("render.terrain.heightmap: no asset \"iland\" in the scene's bake section (did you mean \"island\"?)"));
  EXPECT_THAT(errorOf("  terrain: {heightmap: stars}\n  sky: {}\n"), HasSubstr("asset stars is made by star_field; expected an asset made by island_heightmap or heightmap_file"));
  EXPECT_THAT(errorOf("  terrain: {}\n  sky: {cloud_height: 900}\n"), HasSubstr("render.sky.cloud_height: only together with clouds"));
  EXPECT_THAT(errorOf(g + "  sun: {model: spa}\n"), HasSubstr("render.sun.model: the spa model needs a UTC timeline"));
  EXPECT_THAT(errorOf(g + "  sun: {longitude: 3}\n"), HasSubstr("render.sun.longitude: only for model spa"));
  EXPECT_THAT(errorOf(g + "  time: {utc_start: 2026-06-21T04:00:00Z, utc_end: 2026-06-21T05:00:00Z, step: 60}\n  sun: {declination: 3}\n"),
              HasSubstr("render.sun.declination: only for model orbit"));
  EXPECT_THAT(errorOf(g + "  time: {utc_start: 2026-06-21T04:00:00Z, utc_end: 2026-06-21T05:00:00Z, step: 1200}\n  frames: 5\n"),
              HasSubstr("render.frames: the UTC timeline has 4 frames"));
  EXPECT_THAT(errorOf(g + "  time: {utc_start: 2026-06-21T04:00:00Z, step: 60}\n"), HasSubstr("render.time.utc_end: missing required key"));
  EXPECT_THAT(errorOf(g + "  time: {utc_start: 2026-06-21T04:00:00Z, utc_end: 2026-06-21T05:00:00Z, step: 60, start: 5}\n"),
              HasSubstr("render.time.start: a UTC timeline takes utc_start"));
  EXPECT_THAT(errorOf(g + "  grass: {min_height: 5, max_height: 4}\n"), HasSubstr("render.grass.max_height: 4 m is not above min_height 5 m"));
  EXPECT_THAT(errorOf(g + "  grass: {density: 1000, box: 1000}\n"), HasSubstr("at most 4000000"));
  EXPECT_THAT(errorOf(g + "  post: [{effect: glow, radius: 100}]\n"), HasSubstr("render.post[0].radius: expected a finite number in 0.5..64"));
  EXPECT_THAT(errorOf(g + "  output: renders/frame.exr\n"), HasSubstr("render.output: \"renders/frame.exr\" has no frame number"));
  EXPECT_THAT(errorOf(g + "  unknwn: 1\n"), HasSubstr("render.unknwn: unknown key"));
}

TEST(RenderSettings, RackFocusOnEveryKeyOrNone) {
  const std::string g = std::string(kGroups) + "  depth_of_field: {}\n";
  const ConfigDocument doc = loadConfigString(std::string(kBake) + "render:\n" + g +
                                                  "  camera:\n    - {frame: 0, position: [0, 10, 0], look_at: [1, 10, 0], focus: 3}\n"
                                                  "    - {frame: 9, position: [5, 10, 0], look_at: [6, 10, 0]}\n",
                                              "scene.yaml");
  try {
    readRenderSettings(doc, bake::readBakeScene(doc, {"render"}));
    FAIL() << "focus on one key only was accepted";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("render.camera: give focus on every keyframe (a rack focus) or on none"));
  }
}

TEST(RenderSettings, EveryDocumentedDefaultReadsBackAsTheDefault) {
  // A render section that spells out every default the schema documents reads as the empty one.
  std::string yaml;
  std::function<void(const std::vector<FieldSpec>&, const std::string&)> emit = [&](const std::vector<FieldSpec>& fields, const std::string& indent) {
    for (const FieldSpec& f : fields) {
      if (f.type == FieldType::kGroup && !f.optional) {
        yaml += indent + f.key + ":\n";
        emit(f.fields, indent + "  ");
      } else if (f.type != FieldType::kGroup && f.type != FieldType::kList && !f.fallback.is_null() && f.only_with.empty()) {
        yaml += indent + f.key + ": " + f.fallback.dump() + "\n";
      }
    }
  };
  emit(renderSchema().specs(), "  ");
  const RenderSettings spelled = read(yaml), plain = read(kGroups);
  EXPECT_EQ(spelled.width, plain.width);
  EXPECT_EQ(spelled.timeline.frames(), plain.timeline.frames());
  EXPECT_EQ(spelled.terrain.lod_distance, plain.terrain.lod_distance);
  EXPECT_EQ(spelled.terrain.blinn, plain.terrain.blinn);
  EXPECT_EQ(spelled.sky.star_exposure, plain.sky.star_exposure);
  EXPECT_EQ(spelled.output.name(3), plain.output.name(3));
  EXPECT_EQ(spelled.view, plain.view);
  EXPECT_THAT(yaml, HasSubstr("lod_distance: 300"));
}

}  // namespace
}  // namespace dusk::render
