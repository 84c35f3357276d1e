// The frame renderer. See renderer.h.
#include "dusk/render/renderer.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>

#include "dusk/atmosphere/sky_view.h"
#include "dusk/error.h"
#include "dusk/gen/atmosphere.h"
#include "dusk/gl/framebuffer.h"
#include "dusk/gl/fullscreen.h"
#include "dusk/gl/object.h"
#include "dusk/gl/shader.h"
#include "dusk/output/preview.h"
#include "dusk/post/stack.h"
#include "dusk/scene/grass.h"
#include "dusk/scene/motion.h"
#include "dusk/scene/reflection.h"
#include "dusk/scene/sky.h"
#include "dusk/scene/terrain.h"
#include "dusk/scene/water.h"
#include "dusk/sequence/samples.h"

namespace dusk::render {

namespace {

const std::filesystem::path& fileOf(const AssetFiles& assets, const std::string& name, size_t index, const char* what) {
  auto it = assets.find(name);
  if (it == assets.end() || it->second.size() <= index) throw runtimeError(fmt::format("the {} asset {} has not been baked", what, name));
  return it->second[index];
}

// EXR's standard matrices use row vectors (p' = p M): the transposes of GL's column-vector ones.
// glm's m[c][r] is column c, row r of the GL matrix, i.e. row c, column r of its transpose.
std::array<float, 16> rowMajor(const glm::dmat4& m) {
  std::array<float, 16> rows{};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) rows[static_cast<size_t>(r * 4 + c)] = static_cast<float>(m[r][c]);
  }
  return rows;
}

// The aerial perspective's volume (aerial_perspective.h): froxels across the frame, slices and how
// far they reach (beyond the far plane: the sea runs to the horizon).
constexpr int kAerialWidth = 32, kAerialHeight = 18, kAerialSlices = 32;
constexpr double kAerialDistance = 60000.0;

// Auto exposure's meter: the land's albedo (about the terrain materials' grass and rock), and the
// terrain a ray meets (its normal), marched in steps of two texels through the heightmap's box.
constexpr double kMeterLandAlbedo = 0.15;
// `lo`, `hi`: the heightmap's lowest and highest heights.
std::optional<glm::dvec3> terrainNormalAlong(const io::Heightmap& h, double lo, double hi, const glm::dvec3& eye, const glm::dvec3& d) {
  if (h.z.empty()) return std::nullopt;
  const double ts = h.texel_size, cx = 0.5 * (h.width - 1), cz = 0.5 * (h.height - 1);
  auto height = [&](double x, double z, glm::dvec3* normal) -> std::optional<double> {
    const double tx = x / ts + cx, tz = z / ts + cz;
    if (tx < 1.0 || tz < 1.0 || tx > h.width - 2.0 || tz > h.height - 2.0) return std::nullopt;
    const int i = static_cast<int>(tx), j = static_cast<int>(tz);
    const double fx = tx - i, fz = tz - j;
    const double v = (h.at(i, j) * (1 - fx) + h.at(i + 1, j) * fx) * (1 - fz) + (h.at(i, j + 1) * (1 - fx) + h.at(i + 1, j + 1) * fx) * fz;
    if (normal) *normal = glm::normalize(glm::dvec3(-(h.at(i + 1, j) - h.at(i - 1, j)) / (2 * ts), 1.0, -(h.at(i, j + 1) - h.at(i, j - 1)) / (2 * ts)));
    return v;
  };
  // The stretch of the ray inside the heightmap's box.
  const double half_x = cx * ts, half_z = cz * ts;
  double t0 = 0.0, t1 = 1e7;
  const double lo_c[3] = {-half_x, lo, -half_z}, hi_c[3] = {half_x, hi, half_z};
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (eye[a] < lo_c[a] || eye[a] > hi_c[a]) return std::nullopt;
      continue;
    }
    double ta = (lo_c[a] - eye[a]) / d[a], tb = (hi_c[a] - eye[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  for (double t = t0; t <= t1; t += 2.0 * ts) {
    const glm::dvec3 x = eye + d * t;
    const std::optional<double> g = height(x.x, x.z, nullptr);
    if (g && x.y <= *g) {
      glm::dvec3 n;
      height(x.x, x.z, &n);
      return n;
    }
  }
  return std::nullopt;
}

double elapsedMs(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

struct Renderer::Gpu {
  static constexpr int kMaxPasses = 16;
  Gpu(const gl::GlApi& gl, const RenderSettings& s) : full_screen(gl), stamps(gl, GL_TIMESTAMP, 2 * kMaxPasses), camera(s.camera) {}
  gl::FullScreen full_screen;
  gl::QueryPool stamps;  // timestamps: each pass's start and end
  sequence::CameraPath camera;
  std::unique_ptr<gl::Framebuffer> fb, accumulation, display_fb;
  std::unique_ptr<gl::Program> accumulate, display;
  std::unique_ptr<scene::AtmosphereGpu> atmosphere;  // the physical sky's tables on the GPU (before the passes that use it)
  std::vector<std::unique_ptr<scene::Pass>> passes;  // a sample's, in order
  scene::TerrainPass* terrain = nullptr;             // in passes
  scene::MotionPass* motion = nullptr;               // in passes, with motion vectors
  std::unique_ptr<post::PostStack> post;
  gl::Texture frame_depth;  // the pinhole sample's depth, for the post stack
  gl::Texture aerial_inscatter, aerial_transmittance;  // the frame's aerial perspective (physical sky)
};

Renderer::Renderer(gl::GlContext& context, const RenderSettings& s, const AssetFiles& assets, const std::optional<std::filesystem::path>& shader_dir)
    : context_(context), settings_(s), gpu_(std::make_unique<Gpu>(context.gl(), s)) {
  const gl::GlApi& gl = context.gl();
  Gpu& g = *gpu_;
  g.fb = std::make_unique<gl::Framebuffer>(context, s.width, s.height, GL_RGBA32F);
  g.accumulate = std::make_unique<gl::Program>(context, "fullscreen.vert", "accumulate.frag", shader_dir);
  g.accumulate->set("image0", scene::unit::kImage);
  // Previews on the GPU when OpenColorIO's transform is plain GLSL (no LUT textures).
  if (s.preview) {
    const std::string ocio = output::Preview(s.view).glsl();
    if (!ocio.empty()) {
      g.display = std::make_unique<gl::Program>(context, "fullscreen.vert", "display.frag", shader_dir,
                                                gl::GeneratedSources{{"generated/ocio_display.glsl", ocio}});
      g.display_fb = std::make_unique<gl::Framebuffer>(context, s.width, s.height, GL_RGBA8, false);
      g.display->set("image0", scene::unit::kImage);
    }
  }

  // The sample's passes, in order.
  const auto& star_files = assets.count(s.sky.stars) ? assets.at(s.sky.stars) : std::vector<std::filesystem::path>{};
  if (star_files.size() < 2) throw runtimeError(fmt::format("the star asset {} has no equirect map: set equirect_width > 0", s.sky.stars));
  scene::SkyAssets sky_assets{fileOf(assets, s.sky.dome, 0, "dome"), {}, star_files[1], {}, {}};
  if (!s.sky.gradient.empty()) sky_assets.gradient = fileOf(assets, s.sky.gradient, 0, "sky gradient");
  if (s.sky.model == scene::SkySettings::Model::kPhysical) {
    auto it = assets.find(s.sky.atmosphere);
    if (it == assets.end()) throw runtimeError(fmt::format("the atmosphere asset {} has not been baked", s.sky.atmosphere));
    atmosphere_ = std::make_shared<const atmosphere::Tables>(gen::readAtmosphereTables(it->second));
    if (s.exposure.mode == ExposureSettings::Mode::kAuto) {
      meter_terrain_ = io::readHeightmap(fileOf(assets, s.terrain.heightmap, 0, "heightmap"));
      const auto [lo, hi] = std::minmax_element(meter_terrain_.z.begin(), meter_terrain_.z.end());
      meter_terrain_range_ = {*lo, *hi};
    }
    g.atmosphere = std::make_unique<scene::AtmosphereGpu>(context, atmosphere_, shader_dir);
    sky_assets.atmosphere = g.atmosphere.get();
  }
  if (!s.sky.clouds.empty()) sky_assets.clouds = fileOf(assets, s.sky.clouds, 0, "clouds");
  auto sky = std::make_unique<scene::SkyPass>(context, s.sky, sky_assets, shader_dir);
  auto terrain = std::make_unique<scene::TerrainPass>(
      context, s.terrain,
      scene::TerrainAssets{fileOf(assets, s.terrain.heightmap, 0, "heightmap"), fileOf(assets, s.terrain.normal_map, 0, "normal map"),
                           fileOf(assets, s.terrain.materials, 0, "materials")},
      shader_dir);
  g.terrain = terrain.get();
  std::unique_ptr<scene::WaterPass> water;
  if (!s.water.normals.empty()) {
    water = std::make_unique<scene::WaterPass>(context, s.water, fileOf(assets, s.water.normals, 0, "water normals"), terrain->maps(), s.width,
                                               s.height, shader_dir);
    g.passes.push_back(std::make_unique<scene::ReflectionPass>(gl, *water, *sky, *terrain));
  }
  const scene::TerrainPass& ground = *terrain;
  g.passes.push_back(std::move(sky));
  g.passes.push_back(std::move(terrain));
  if (!s.grass.texture.empty()) {
    // Grass where the terrain is grass: from halfway into the grass layer's blend to where snow begins.
    g.passes.push_back(std::make_unique<scene::GrassPass>(context, s.grass, static_cast<uint64_t>(s.sky.wind.seed),
                                                          fileOf(assets, s.grass.texture, 0, "grass"), ground.maps(), ground.grassBottom(),
                                                          ground.snowStart(), shader_dir));
  }
  if (water) g.passes.push_back(std::move(water));
  if (s.motion_vectors) {
    auto motion = std::make_unique<scene::MotionPass>(context, g.camera, s.width, s.height, shader_dir);
    g.motion = motion.get();
    g.passes.push_back(std::move(motion));
  }
  DUSK_CHECK(static_cast<int>(g.passes.size()) + 1 <= Gpu::kMaxPasses, "{} passes", g.passes.size());

  if (!s.post.empty()) {
    g.post = std::make_unique<post::PostStack>(context, s.post, s.width, s.height, shader_dir);
    g.frame_depth = gl::createTexture(gl, GL_TEXTURE_2D);
    const GLuint t = g.frame_depth.id();
    gl.TextureStorage2D(t, 1, GL_DEPTH_COMPONENT32F, s.width, s.height);
    gl.TextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TextureParameteri(t, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TextureParameteri(t, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  context.check("renderer set-up");
}

Renderer::~Renderer() = default;

bool Renderer::displaysOnGpu() const { return gpu_->display != nullptr; }

std::vector<std::pair<std::string, std::string>> Renderer::passes() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& p : gpu_->passes) out.emplace_back(p->name(), fmt::format("reads {}; writes {}", p->reads(), p->writes()));
  return out;
}

Image RenderedFrame::scene() const {
  Image img;
  img.width = width;
  img.height = height;
  if (blender_names) {
    img.channels = {"ViewLayer.Combined.R", "ViewLayer.Combined.G", "ViewLayer.Combined.B", "ViewLayer.Combined.A", "ViewLayer.Depth.Z"};
    if (!motion.empty()) img.channels.insert(img.channels.end(), {"ViewLayer.Vector.X", "ViewLayer.Vector.Y", "ViewLayer.Vector.Z", "ViewLayer.Vector.W"});
  } else {
    img.channels = {"R", "G", "B", "A", "Z"};
    if (!motion.empty()) img.channels.insert(img.channels.end(), {"forward.u", "forward.v", "backward.u", "backward.v"});
  }
  const size_t nc = img.channels.size();
  img.pixels.resize(img.pixelCount() * nc);
  for (size_t p = 0; p < img.pixelCount(); ++p) {
    float* o = &img.pixels[p * nc];
    if (!motion.empty()) {
      const float* m = &motion[p * 4];  // forward u, v, backward u, v
      if (blender_names) {
        // Blender's Vector: xy from the previous position to this one, zw from this one to the next.
        o[5] = -m[2];
        o[6] = -m[3];
        o[7] = m[0];
        o[8] = m[1];
      } else {
        std::copy_n(m, 4, o + 5);
      }
    }
    for (int c = 0; c < 3; ++c) o[c] = rgba[p * 4 + c];
    o[3] = 1.0f;
    const double d = depth[p];
    // GL depth in [0, 1] back to the distance along the view axis; the sky is "infinitely" far.
    o[4] = d >= 1.0 ? 65504.0f : static_cast<float>(kNearPlane * kFarPlane / (kFarPlane - d * (kFarPlane - kNearPlane)));
  }
  img.attributes = attributes;
  img.matrices = matrices;
  return img;
}

std::optional<Image> RenderedFrame::preview() const {
  if (display.empty()) return std::nullopt;
  Image img;
  img.width = width;
  img.height = height;
  img.channels = {"R", "G", "B", "A"};
  img.pixel_type = "uint8";
  img.pixels.resize(display.size());
  for (size_t i = 0; i < display.size(); ++i) img.pixels[i] = static_cast<float>(display[i]) / 255.0f;
  return img;
}

scene::PassView Renderer::sampleView(int frame, int sample, const sequence::FrameSample& fs) const {
  const RenderSettings& s = settings_;
  const double aspect = static_cast<double>(s.width) / s.height;
  // What a sample sees, at its own time: everything animated (camera, sun, clouds, wind, water)
  // is evaluated there, so all of it blurs.
  const double t = static_cast<double>(frame) + fs.time;
  const sequence::TimeOfDay time = s.timeline.at(t);
  const sequence::CameraPose pose = gpu_->camera.at(t);
  const glm::dmat4 pinhole = sequence::viewMatrix(pose);
  glm::dmat4 view = pinhole, p = sequence::projectionMatrix(pose, aspect);
  if (s.lens.f_stop > 0) {
    const double radius = sequence::apertureRadius(sequence::focalLengthMm(pose.fov_deg, aspect, s.lens.sensor_width), s.lens.f_stop);
    sequence::lensView(pinhole, p, radius * fs.lens, pose.focus > 0 ? pose.focus : s.lens.focus_distance, view, p);
  }
  p = sequence::shiftedProjection(p, 2.0 * fs.pixel.x / s.width, 2.0 * fs.pixel.y / s.height);
  scene::PassView v;
  v.view = view;
  v.projection = p;
  v.eye = glm::dvec3(glm::inverse(view)[3]);
  v.placement_eye = pose.position;
  v.forward = pose.orientation * glm::dvec3(0.0, 0.0, -1.0);
  v.frame = static_cast<double>(frame);
  v.sample = sample;
  v.seconds = time.seconds;
  v.sun = light::sunAt(s.sun, time);
  if (atmosphere_) light::lightThroughAtmosphere(v.sun, *atmosphere_, std::max(pose.position.y, 0.0), light::luminanceOfMagnitude(s.sky.airglow));
  v.wind = sequence::windAt(s.sky.wind, time.seconds);
  return v;
}

void Renderer::renderSample(const scene::PassView& view, int samples, std::vector<float>& depth) {
  const gl::GlApi& gl = context_.gl();
  Gpu& g = *gpu_;
  gl::PassClock clock(gl, g.stamps.data(), Gpu::kMaxPasses);
  for (const auto& pass : g.passes) {
    if (!pass->drawsSample(view.sample)) continue;
    clock.begin(pass->name());
    pass->draw(view, *g.fb);
    clock.end();
  }
  if (view.sample == 0 && g.post) {
    gl.CopyImageSubData(g.fb->depthTexture(), GL_TEXTURE_2D, 0, 0, 0, 0, g.frame_depth.id(), GL_TEXTURE_2D, 0, 0, 0, 0, settings_.width,
                        settings_.height, 1);
  }
  if (samples > 1) {
    clock.begin("accumulate");
    g.accumulation->bind();
    if (view.sample == 0) {
      gl.ClearColor(0, 0, 0, 0);
      gl.Clear(GL_COLOR_BUFFER_BIT);
    }
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_ONE, GL_ONE);
    g.accumulate->set("weight", 1.0f / static_cast<float>(samples));
    g.full_screen.draw(*g.accumulate, g.fb->colorTexture());
    gl.Disable(GL_BLEND);
    clock.end();
  }
  context_.check("frame");
  clock.addTo(timing_);
  if (view.sample == 0) {
    const auto read_start = std::chrono::steady_clock::now();
    depth = g.fb->readDepth();
    timing_.readback_ms += elapsedMs(read_start);
  }
}

RenderedFrame Renderer::render(int frame, int samples, const std::function<void(int)>& on_sample) {
  const gl::GlApi& gl = context_.gl();
  const RenderSettings& s = settings_;
  Gpu& g = *gpu_;
  const auto clock_start = std::chrono::steady_clock::now();
  timing_ = gl::FrameTiming{};
  samples = std::max(samples, 1);
  if (samples > 1 && !g.accumulation) g.accumulation = std::make_unique<gl::Framebuffer>(context_, s.width, s.height, GL_RGBA32F, false);
  std::vector<float> depth;
  const std::vector<sequence::FrameSample> schedule = sequence::frameSamples(samples, s.shutter, s.lens);
  // The exposure first, while the GL threads are idle (metered after the passes, it shared the
  // cores with llvmpipe's rasterisers finishing them, and cost 3x its own time).
  const std::optional<double> ev100 = frameEv100(frame);
  if (atmosphere_) prepareAerialPerspective(sampleView(frame, 0, schedule[0]));
  for (int sample = 0; sample < samples; ++sample) {
    if (on_sample) on_sample(sample);
    scene::PassView view = sampleView(frame, sample, schedule[static_cast<size_t>(sample)]);
    if (atmosphere_) {
      view.aerial_distance = static_cast<float>(kAerialDistance);
      view.aerial_frame = glm::vec2(static_cast<float>(s.width), static_cast<float>(s.height));
    }
    renderSample(view, samples, depth);
  }
  // The frame's own instant (its attributes, the AOVs' reference).
  const sequence::TimeOfDay frame_time = s.timeline.at(frame);
  const gl::Framebuffer* result = samples > 1 ? g.accumulation.get() : g.fb.get();
  if (g.post) {
    gl::PassClock clock(gl, g.stamps.data(), Gpu::kMaxPasses);
    result = &g.post->apply(*result, g.frame_depth.id(), frame_time.seconds, kNearPlane, kFarPlane, clock);
    clock.addTo(timing_);
  }
  RenderedFrame out;
  out.exposure_scale = static_cast<float>(ev100 ? exposureScale(*ev100) : std::exp2(s.exposure.stops));
  if (g.display) {
    g.display->set("exposure_scale", out.exposure_scale);
    gl::PassClock clock(gl, g.stamps.data(), Gpu::kMaxPasses);
    clock.begin("display");
    g.display_fb->bind();
    g.full_screen.draw(*g.display, result->colorTexture());
    clock.end();
    context_.check("display preview");
    clock.addTo(timing_);
  }
  const auto read_start = std::chrono::steady_clock::now();
  out.rgba = result->readColor();
  if (g.motion) out.motion = g.motion->read();
  if (g.display) out.display = g.display_fb->readBytes();
  timing_.readback_ms += elapsedMs(read_start);
  out.width = s.width;
  out.height = s.height;
  out.blender_names = s.blender_aov_names;
  out.depth = std::move(depth);
  out.attributes = frameAttributes(frame, samples);
  out.attributes["exposure_scale"] = out.exposure_scale;
  if (ev100) out.attributes["ev100"] = static_cast<float>(*ev100);
  const sequence::CameraPose frame_pose = g.camera.at(static_cast<double>(frame));
  const glm::dmat4 frame_view = sequence::viewMatrix(frame_pose);
  out.matrices["worldToCamera"] = rowMajor(frame_view);
  out.matrices["worldToNDC"] = rowMajor(sequence::projectionMatrix(frame_pose, static_cast<double>(s.width) / s.height) * frame_view);
  timing_.total_ms = elapsedMs(clock_start);
  return out;
}

void Renderer::prepareAerialPerspective(const scene::PassView& view) {
  const gl::GlApi& gl = context_.gl();
  Gpu& g = *gpu_;
  // The froxel columns' directions through the sample's view.
  const glm::dmat4 inverse = glm::inverse(view.projection * view.view);
  std::vector<glm::dvec3> directions;
  directions.reserve(static_cast<size_t>(kAerialWidth) * kAerialHeight);
  for (int j = 0; j < kAerialHeight; ++j) {
    for (int i = 0; i < kAerialWidth; ++i) {
      const double x = (i + 0.5) / kAerialWidth * 2.0 - 1.0, y = (j + 0.5) / kAerialHeight * 2.0 - 1.0;
      const glm::dvec4 near = inverse * glm::dvec4(x, y, -1.0, 1.0), far = inverse * glm::dvec4(x, y, 1.0, 1.0);
      directions.push_back(glm::normalize(glm::dvec3(far) / far.w - glm::dvec3(near) / near.w));
    }
  }
  g.atmosphere->aerialPerspective(view.eye, directions, kAerialWidth, kAerialHeight, view.sun.direction, kAerialSlices, kAerialDistance,
                                  g.aerial_inscatter, g.aerial_transmittance);
  gl.BindTextureUnit(scene::unit::kAerialInscatter, g.aerial_inscatter.id());
  gl.BindTextureUnit(scene::unit::kAerialTransmittance, g.aerial_transmittance.id());
}

std::optional<double> Renderer::frameEv100(int frame) const {
  const ExposureSettings& e = settings_.exposure;
  if (e.mode == ExposureSettings::Mode::kStops) return std::nullopt;
  if (e.mode == ExposureSettings::Mode::kEv100) return e.ev100;
  // The readings at this frame's time and its neighbours', compensated and each held at the
  // camera's limit first, so that the night's depth does not pull the dusk's exposure, smoothed
  // (exposure.h).
  const double ev = smoothedReading([&](double t) { return heldEv100(meteredEv100(t) - e.compensation, e.min_ev100); }, frame, e.smoothing);
  return std::max(ev, e.min_ev100);
}

double Renderer::meteredEv100(double t) const {
  if (auto it = meter_readings_.find(t); it != meter_readings_.end()) return it->second;
  const RenderSettings& s = settings_;
  const atmosphere::Parameters& p = atmosphere_->parameters;
  const sequence::CameraPose pose = gpu_->camera.at(t);
  const light::Sun sun = light::sunAt(s.sun, s.timeline.at(t));
  const double r = p.bottom_radius + std::clamp(pose.position.y, 1.0, p.top_radius - p.bottom_radius - 1.0);
  // A coarse sky-view table (16x16 a half, 16 steps): the meter's reading, not the picture.
  const atmosphere::SkyView view = atmosphere::computeSkyView(p, atmosphere_->transmittance, atmosphere_->multiple_scattering, r,
                                                              sun.direction.y, 2, &atmosphere_->irradiance, 16, 16, 16);
  const double night = light::luminanceOfMagnitude(s.sky.airglow), theta_h = atmosphere::skyViewHorizon(p, r);
  const double aspect = static_cast<double>(s.width) / s.height, tan_x = std::tan(0.5 * pose.fov_deg * std::numbers::pi / 180.0);
  const glm::dvec2 sun_h(sun.direction.x, sun.direction.z);
  const bool water = !s.water.normals.empty();
  double log_sum = 0.0;
  const int nx = 16, ny = 9;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const glm::dvec3 camera_ray(((i + 0.5) / nx * 2.0 - 1.0) * tan_x, ((j + 0.5) / ny * 2.0 - 1.0) * tan_x / aspect, -1.0);
      const glm::dvec3 d = glm::normalize(pose.orientation * camera_ray);
      const glm::dvec2 h(d.x, d.z);
      const double phi = glm::length(h) < 1e-9 || glm::length(sun_h) < 1e-9
                             ? 0.0
                             : std::acos(std::clamp(glm::dot(glm::normalize(h), glm::normalize(sun_h)), -1.0, 1.0));
      double y = 0.0;
      if (const std::optional<glm::dvec3> n = terrainNormalAlong(meter_terrain_, meter_terrain_range_.x, meter_terrain_range_.y, pose.position, d)) {
        // The land: a Lambertian surface of the materials' typical albedo under the sun through the
        // air and the sky's irradiance (horizontal), without the haze between.
        const double cos_sun = std::max(glm::dot(*n, sun.direction), 0.0);
        const glm::dvec3 e = atmosphere::transmittanceToSun(p, atmosphere_->transmittance, r, sun.direction.y) * cos_sun +
                             atmosphere::irradiance(p, atmosphere_->irradiance, r, sun.direction.y);
        y = kMeterLandAlbedo / std::numbers::pi * atmosphere::kSolarIlluminance * atmosphere::luminance(e) + night * kMeterLandAlbedo;
      } else {
        // Below the horizon a scene with water sees the sea: the sky mirrored, times the water's
        // Fresnel reflectance (Schlick, n = 1.33), which goes to 1 at grazing angles.
        const bool sea = water && d.y < 0.0;
        const glm::dvec3 seen = sea ? glm::dvec3(d.x, -d.y, d.z) : d;
        const double fresnel = sea ? 0.02 + 0.98 * std::pow(1.0 - std::abs(d.y), 5.0) : 1.0;
        const atmosphere::SkyLight l = view.light(seen.y, phi);
        y = atmosphere::kSolarIlluminance * atmosphere::luminance(l.radiance(p, glm::dot(seen, sun.direction)));
        if (std::acos(std::clamp(seen.y, -1.0, 1.0)) < theta_h) y += night * atmosphere::luminance(l.transmittance);
        y *= fresnel;
      }
      log_sum += std::log(std::max(y, 1e-12));
    }
  }
  const double ev = ev100OfLuminance(std::exp(log_sum / (nx * ny)));
  meter_readings_[t] = ev;
  return ev;
}

std::map<std::string, ImageAttribute> Renderer::frameAttributes(int frame, int samples) const {
  const RenderSettings& s = settings_;
  const sequence::TimeOfDay frame_time = s.timeline.at(frame);
  const light::Sun frame_sun = light::sunAt(s.sun, frame_time);
  std::map<std::string, ImageAttribute> a;
  a["frame"] = frame;
  a["terrain_patches"] = static_cast<int>(gpu_->terrain->patches());
  a["samples"] = samples;
  a["terrain_triangles"] = static_cast<int>(gpu_->terrain->triangles());
  if (frame_time.utc_seconds) {
    a["utc"] = sequence::formatUtc(*frame_time.utc_seconds);
    // Local mean solar time at the observer's longitude.
    a["time_of_day"] = static_cast<float>(std::fmod(frame_time.hours + s.sun.observer.longitude_deg / 15.0 + 48.0, 24.0));
  } else {
    a["time_of_day"] = static_cast<float>(std::fmod(frame_time.hours, 24.0));
  }
  a["sun_elevation"] = static_cast<float>(frame_sun.elevation_deg);
  a["sun_azimuth"] = static_cast<float>(frame_sun.azimuth_deg);
  if (!s.sky.clouds.empty()) a["wind_direction"] = static_cast<float>(sequence::windAt(s.sky.wind, frame_time.seconds).angle_deg);
  a["sun_direction"] = fmt::format("{:.6f} {:.6f} {:.6f}", frame_sun.direction.x, frame_sun.direction.y, frame_sun.direction.z);
  return a;
}

}  // namespace dusk::render
