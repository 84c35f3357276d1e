// The sky_environment generator: orientation, determinism, the u = 0/1 seam, attributes and bad input.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>

#include "dusk/astro/spa.h"
#include "dusk/astro/utc.h"
#include "dusk/config.h"
#include "dusk/error.h"
#include "dusk/gen/registry.h"
#include "dusk/io/exr_io.h"
#include "dusk/atomic_file.h"
#include "test_support.h"

namespace dusk::gen {
namespace {

// Files in a folder, by output name.
struct FolderSink : ArtifactSink {
  std::filesystem::path dir;
  std::vector<std::filesystem::path> files;
  explicit FolderSink(std::filesystem::path d) : dir(std::move(d)) { std::filesystem::create_directories(dir); }
  std::filesystem::path file(std::string_view name) override { return files.emplace_back(dir / std::string(name)); }
};

Params paramsOf(const char* name, const std::string& yaml) {
  const ConfigDocument doc = loadConfigString(yaml, "scene.yaml");
  return readParams(*findGenerator(name), ConfigMap::root(doc));
}

// The default atmosphere's tables, baked once into a folder.
const std::vector<std::filesystem::path>& atmosphereFiles() {
  static test::TempDir dir;
  static std::vector<std::filesystem::path> files = [] {
    FolderSink sink(dir / "atmosphere");
    GenerateContext ctx;
    ctx.jobs = 2;
    findGenerator("atmosphere")->generate(paramsOf("atmosphere", "preset: clear\n"), ctx, sink);
    return sink.files;
  }();
  return files;
}

std::vector<std::filesystem::path> bake(const std::string& yaml, const std::filesystem::path& dir, int jobs = 2) {
  const Generator& g = *findGenerator("sky_environment");
  FolderSink sink(dir);
  GenerateContext ctx;
  ctx.jobs = jobs;
  ctx.input_files["atmosphere"] = atmosphereFiles();
  g.generate(paramsOf("sky_environment", yaml), ctx, sink);
  return sink.files;
}

float luminance(const Image& img, int x, int y) {
  const float* p = &img.pixels[(static_cast<size_t>(y) * img.width + x) * 3];
  return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
}

float attribute(const Image& img, const std::string& name) { return std::get<float>(img.attributes.at(name)); }

TEST(SkyEnvironment, TheSunsBrightestPixelIsAtItsAzimuthAndElevation) {
  test::TempDir dir;
  const auto files = bake("sun_elevations: [10, 35]\nsun_azimuth: 250\nwidth: 512\nsun_disc: true\n", dir.path());
  ASSERT_EQ(files.size(), 2u);
  for (size_t k = 0; k < files.size(); ++k) {
    const Image img = io::readExr(files[k]);
    ASSERT_EQ(img.width, 512);
    ASSERT_EQ(img.height, 256);
    int bx = 0, by = 0;
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width; ++x) {
        if (luminance(img, x, y) > luminance(img, bx, by)) bx = x, by = y;
      }
    }
    const double azimuth = 360.0 * (bx + 0.5) / img.width, elevation = 90.0 - 180.0 * (by + 0.5) / img.height;
    const double want = k == 0 ? 10.0 : 35.0;
    EXPECT_NEAR(azimuth, 250.0, 360.0 / img.width) << k;
    EXPECT_NEAR(elevation, want, 180.0 / img.height) << k;
    EXPECT_FLOAT_EQ(attribute(img, "sun_elevation"), static_cast<float>(want));
    EXPECT_FLOAT_EQ(attribute(img, "sun_azimuth"), 250.0f);
    // The disc's radiance: the direct sun's illuminance over the disc's solid angle, about 1e9 cd/m2 at 35 degrees.
    if (k == 1) {
      EXPECT_GT(luminance(img, bx, by), 5e8f);
    }
    // Toward the sun brighter than away from it, at the sun's elevation.
    const int away = (bx + img.width / 2) % img.width;
    EXPECT_GT(luminance(img, (bx + 6) % img.width, by), 1.5f * luminance(img, away, by));
  }
}

// The disc's light (the image with the disc less the one without, integrated over the pixels'
// solid angles) is the direct sun's irradiance (the attribute, from the transmittance table) at
// any width: the disc spans about 3 pixels across at 2048, and is a fraction of one at 128.
TEST(SkyEnvironment, TheDiscCarriesTheDirectSunsLightAtAnyWidth) {
  for (int width : {128, 512, 2048}) {
    test::TempDir dir;
    const std::string yaml = fmt::format("sun_elevations: [23]\nsun_azimuth: 131\nwidth: {}\n", width);
    const Image with = io::readExr(bake(yaml + "sun_disc: true\n", dir / "with").at(0));
    const Image without = io::readExr(bake(yaml, dir / "without").at(0));
    glm::dvec3 light(0.0);
    const double pi = 3.14159265358979323846;
    for (int y = 0; y < with.height; ++y) {
      const double top = 0.5 * pi - pi * y / with.height, bottom = 0.5 * pi - pi * (y + 1) / with.height;
      const double solid_angle = 2.0 * pi / with.width * (std::sin(top) - std::sin(bottom));
      for (int x = 0; x < with.width; ++x) {
        for (int c = 0; c < 3; ++c) {
          const size_t k = (static_cast<size_t>(y) * with.width + x) * 3 + c;
          light[c] += (static_cast<double>(with.pixels[k]) - without.pixels[k]) * solid_angle;
        }
      }
    }
    const glm::vec3 direct = std::get<glm::vec3>(with.attributes.at("sun_irradiance"));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(light[c] / direct[c], 1.0, 0.01) << "width " << width << " channel " << c;
  }
}

TEST(SkyEnvironment, AttributesAndUnits) {
  test::TempDir dir;
  const Image img = io::readExr(bake("sun_elevations: [30]\nwidth: 64\n", dir.path()).at(0));
  const glm::vec3 solar = std::get<glm::vec3>(img.attributes.at("solar_irradiance"));
  EXPECT_EQ(solar, glm::vec3(133800.0f));
  const glm::vec3 direct = std::get<glm::vec3>(img.attributes.at("sun_irradiance"));
  // The direct sun at 30 degrees: blue dimmed more than red, all of it less than above the air.
  EXPECT_LT(direct.z, direct.x);
  EXPECT_LT(direct.x, solar.x);
  EXPECT_GT(direct.z, 0.3f * solar.z);
  EXPECT_NE(std::get<std::string>(img.attributes.at("units")).find("cd/m2"), std::string::npos);
  EXPECT_FLOAT_EQ(attribute(img, "sun_azimuth"), 180.0f);  // the default: south
  // Without the disc nothing is near the sun's radiance; the sky at 30 degrees is a few kcd/m2.
  float peak = 0.0f, zenith = luminance(img, 0, 0);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) peak = std::max(peak, luminance(img, x, y));
  }
  EXPECT_LT(peak, 1e6f);
  EXPECT_GT(zenith, 500.0f);
  EXPECT_LT(zenith, 5000.0f);
  const auto info = io::inspectExr(bake("sun_elevations: [30]\nwidth: 64\nprecision: half\n", dir / "half").at(0));
  EXPECT_EQ(info.at(0).channels.at(0), "B half");
  // A low sun's aureole in half floats: held at 65504, never infinite.
  const Image low = io::readExr(bake("sun_elevations: [1]\nwidth: 256\nprecision: half\n", dir / "low").at(0));
  for (float v : low.pixels) ASSERT_TRUE(std::isfinite(v) && v <= 65504.0f) << v;
}

TEST(SkyEnvironment, DeterministicWhateverTheThreads) {
  test::TempDir dir;
  const std::string yaml = "sun_elevations: [-3]\nsun_azimuth: 100\nwidth: 128\nsun_disc: true\n";
  const auto a = bake(yaml, dir / "a", 1), b = bake(yaml, dir / "b", 2);
  EXPECT_EQ(readFile(a.at(0)), readFile(b.at(0)));
}

TEST(SkyEnvironment, TilesAcrossTheSeam) {
  // With the sun in the north the seam (u = 0 = 1) runs through it: columns mirror about it, and
  // the step across the seam is no larger than the steps beside it.
  test::TempDir dir;
  const Image img = io::readExr(bake("sun_elevations: [20]\nsun_azimuth: 0\nwidth: 256\n", dir.path()).at(0));
  const int w = img.width;
  for (int y = 0; y < img.height; y += 7) {
    for (int x = 0; x < w / 2; x += 5) EXPECT_NEAR(luminance(img, x, y), luminance(img, w - 1 - x, y), 1e-3f * luminance(img, x, y)) << x << " " << y;
    const float seam = std::abs(luminance(img, 0, y) - luminance(img, w - 1, y));
    const float beside = std::max(std::abs(luminance(img, 1, y) - luminance(img, 0, y)), std::abs(luminance(img, w - 1, y) - luminance(img, w - 2, y)));
    EXPECT_LE(seam, 1.5f * beside + 1e-3f * luminance(img, 0, y)) << y;
  }
}

TEST(SkyEnvironment, UtcInstantsGoThroughTheSpa) {
  // Greenwich at the June solstice's noon: the sun due south at 90 - 51.48 + 23.44 degrees.
  test::TempDir dir;
  const Image img = io::readExr(bake("utc: [2026-06-21T12:02:00Z]\nlatitude: 51.4779\nlongitude: 0\nwidth: 32\n", dir.path()).at(0));
  EXPECT_NEAR(attribute(img, "sun_elevation"), 90.0 - 51.4779 + 23.44, 0.2);
  EXPECT_NEAR(attribute(img, "sun_azimuth"), 180.0, 1.0);
  EXPECT_EQ(std::get<std::string>(img.attributes.at("utc")), "2026-06-21T12:02:00Z");
}

TEST(SkyEnvironment, BadInputIsAConfigErrorNamingTheKey) {
  auto fails = [](const std::string& yaml, const std::string& words) {
    try {
      paramsOf("sky_environment", yaml);
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const Error& e) {
      EXPECT_EQ(e.exitCode(), ExitCode::kUsage) << yaml;
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  fails("sun_elevations: []\n", "sun_elevations: expected a sequence of 1 to 256 finite numbers");
  fails("sun_elevations: [10, 95]\n", "sun_elevations[1]");
  fails("width: 2048\n", "either sun_elevations or utc");
  fails("sun_elevations: [10]\nutc: [2026-06-21T12:00:00Z]\n", "either sun_elevations or utc");
  fails("sun_elevations: [10]\nwidth: 0\n", "width");
  fails("sun_elevations: [10]\nwidth: 16386\n", "16..16384");
  fails("sun_elevations: [10]\nwidth: 101\n", "must be even");
  fails("utc: [2026-06-21T12:00:00Z]\nlongitude: 0\n", "needs latitude");
  fails("utc: [2026-06-31T12:00:00Z]\nlatitude: 10\nlongitude: 0\n", "utc[0] 2026-06-31T12:00:00Z is not an ISO 8601");
  fails("utc: []\nlatitude: 10\nlongitude: 0\n", "utc: expected a sequence of 1 to 256 strings");
  fails("sun_elevations: [10]\nlatitude: 10\n", "latitude and longitude go with utc");
  fails("utc: [2026-06-21T12:00:00Z]\nlatitude: 10\nlongitude: 0\nsun_azimuth: 90\n", "sun_azimuth: goes with sun_elevations");
  fails("sun_elevations: [10]\nsun_disc: true\nprecision: half\n", "beyond half floats' 65504");
}

}  // namespace
}  // namespace dusk::gen
