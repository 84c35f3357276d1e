#include "dusk/render/renderer.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "dusk/atomic_file.h"
#include "dusk/error.h"
#include "dusk/gen/terrain.h"
#include "dusk/io/draco_io.h"
#include "dusk/io/exr_io.h"
#include "dusk/gl/framebuffer.h"
#include "dusk/gl/mesh.h"
#include "dusk/gl/texture.h"
#include "dusk/gl/shader.h"
#include "dusk/output/preview.h"
#include "dusk/post/stack.h"
#include "dusk/scene/grass.h"
#include "dusk/scene/water.h"
#include "dusk/sequence/samples.h"
#include "dusk/scene/terrain_lod.h"

namespace dusk::render {

double gradientU(double e) {
  if (e >= 30.0) return 0.0;
  if (e >= 10.0) return 0.3 * (30.0 - e) / 20.0;
  if (e >= -10.0) return 0.5 - 0.02 * e;
  if (e >= -18.0) return 0.7 + 0.3 * (-10.0 - e) / 8.0;
  return 1.0;
}

namespace {

constexpr double kNear = kNearPlane, kFar = kFarPlane;

// A camera pose's view matrix (world to camera) and projection.
glm::dmat4 viewOf(const sequence::CameraPose& pose) {
  return glm::inverse(glm::translate(glm::dmat4(1.0), pose.position) * glm::mat4_cast(pose.orientation));
}
glm::dmat4 projectionOf(const sequence::CameraPose& pose, double aspect) { return glm::perspective(glm::radians(pose.fov_deg), aspect, kNear, kFar); }

// The LOD patch grid: (grid + 1)² vertices with integer coordinates, indexed for quads x quads.
// A patch: `quads` x `quads` quads of a (grid + 1)² vertex grid, vertices (i, j, 0), and a skirt
// around it: each border vertex once more as (i, j, 1), which terrain.vert lowers, joined to the
// border by a strip of quads. The skirt hides the pinholes that float rounding and the geomorph
// can leave where patches of two levels meet (8 · quads triangles).
void uploadPatchGrid(gl::GpuMesh& mesh, const gl::GlApi& gl, int grid, int quads) {
  std::vector<float> v;
  for (int j = 0; j <= grid; ++j) {
    for (int i = 0; i <= grid; ++i) v.insert(v.end(), {static_cast<float>(i), static_cast<float>(j), 0.0f});
  }
  std::vector<uint32_t> idx;
  const uint32_t row = static_cast<uint32_t>(grid + 1);
  for (int j = 0; j < quads; ++j) {
    for (int i = 0; i < quads; ++i) {
      const uint32_t a = static_cast<uint32_t>(j) * row + static_cast<uint32_t>(i), b = a + row, c = a + 1, d = b + 1;
      idx.insert(idx.end(), {a, b, c, c, b, d});  // split along (0,1)-(1,0), as terrain.vert assumes
    }
  }
  // The border, once around: (0,0) -> (q,0) -> (q,q) -> (0,q) -> (0,0).
  std::vector<std::pair<int, int>> ring;
  for (int i = 0; i < quads; ++i) ring.emplace_back(i, 0);
  for (int j = 0; j < quads; ++j) ring.emplace_back(quads, j);
  for (int i = quads; i > 0; --i) ring.emplace_back(i, quads);
  for (int j = quads; j > 0; --j) ring.emplace_back(0, j);
  const uint32_t first_skirt = static_cast<uint32_t>(v.size() / 3);
  for (const auto& [i, j] : ring) v.insert(v.end(), {static_cast<float>(i), static_cast<float>(j), 1.0f});
  const uint32_t n = static_cast<uint32_t>(ring.size());
  for (uint32_t k = 0; k < n; ++k) {
    const uint32_t next = (k + 1) % n;
    const uint32_t a = static_cast<uint32_t>(ring[k].second) * row + static_cast<uint32_t>(ring[k].first);
    const uint32_t b = static_cast<uint32_t>(ring[next].second) * row + static_cast<uint32_t>(ring[next].first);
    idx.insert(idx.end(), {a, b, first_skirt + next, a, first_skirt + next, first_skirt + k});
  }
  mesh.upload(gl, v.data(), v.size(), 3, idx);
}

const std::filesystem::path& fileOf(const AssetFiles& assets, const std::string& name, size_t index, const char* what) {
  auto it = assets.find(name);
  if (it == assets.end() || it->second.size() <= index) throw runtimeError(fmt::format("the {} asset {} has not been baked", what, name));
  return it->second[index];
}

}  // namespace

struct Renderer::Gpu {
  std::unique_ptr<gl::Program> sky, terrain, accumulate, display, motion;
  std::unique_ptr<gl::Framebuffer> fb, accumulation, display_fb, motion_fb;
  GLuint empty_vao = 0;  // full-screen triangles come from gl_VertexID
  gl::GpuMesh dome, full, quadrant;
  std::unique_ptr<scene::TerrainLod> lod;
  std::unique_ptr<sequence::CameraPath> camera;
  scene::TerrainMaps maps;
  std::unique_ptr<scene::GrassPass> grass;
  std::unique_ptr<scene::WaterPass> water;
  std::unique_ptr<post::PostStack> post;
  GLuint frame_depth = 0;  // the pinhole sample's depth, for the post stack
  GLuint gradient = 0, stars = 0, normals = 0, albedo = 0, detail = 0, clouds = 0, heights = 0;
  static constexpr int kMaxPasses = 16;
  GLuint stamps[2 * kMaxPasses] = {};  // timestamps: each pass's start and end
  const gl::GlApi* gl = nullptr;
  ~Gpu() {
    if (!gl) return;
    GLuint t[] = {gradient, stars, normals, albedo, detail, clouds, heights, frame_depth};
    gl->DeleteTextures(8, t);
    gl->DeleteVertexArrays(1, &empty_vao);
    gl->DeleteQueries(2 * kMaxPasses, stamps);
  }
};

Renderer::Renderer(gl::GlContext& context, const RenderSettings& s, const AssetFiles& assets, const std::optional<std::filesystem::path>& shader_dir)
    : context_(context), settings_(s), gpu_(std::make_unique<Gpu>()) {
  const gl::GlApi& gl = context.gl();
  gpu_->gl = &gl;
  gl.CreateQueries(GL_TIMESTAMP, 2 * Gpu::kMaxPasses, gpu_->stamps);
  gpu_->sky = std::make_unique<gl::Program>(context, "sky.vert", "sky.frag", shader_dir);
  gpu_->terrain = std::make_unique<gl::Program>(context, "terrain.vert", "terrain.frag", shader_dir);
  gpu_->fb = std::make_unique<gl::Framebuffer>(context, s.width, s.height, GL_RGBA32F);
  gpu_->camera = std::make_unique<sequence::CameraPath>(s.camera);
  gl.CreateVertexArrays(1, &gpu_->empty_vao);
  gpu_->accumulate = std::make_unique<gl::Program>(context, "fullscreen.vert", "accumulate.frag", shader_dir);
  gl.ProgramUniform1i(gpu_->accumulate->id(), gpu_->accumulate->uniform("image0"), 0);
  if (s.motion_vectors) {
    gpu_->motion = std::make_unique<gl::Program>(context, "fullscreen.vert", "motion.frag", shader_dir);
    gpu_->motion_fb = std::make_unique<gl::Framebuffer>(context, s.width, s.height, GL_RGBA32F, false);
    gl.ProgramUniform1i(gpu_->motion->id(), gpu_->motion->uniform("depth_texture"), 0);
    gl.ProgramUniform2f(gpu_->motion->id(), gpu_->motion->uniform("viewport"), static_cast<float>(s.width), static_cast<float>(s.height));
  }
  // Previews on the GPU when OpenColorIO's transform is plain GLSL (no LUT textures).
  if (s.preview) {
    const std::string ocio = output::Preview(s.view).glsl();
    if (!ocio.empty()) {
      gpu_->display = std::make_unique<gl::Program>(context, "fullscreen.vert", "display.frag", shader_dir,
                                                gl::GeneratedSources{{"generated/ocio_display.glsl", ocio}});
      gpu_->display_fb = std::make_unique<gl::Framebuffer>(context, s.width, s.height, GL_RGBA8, false);
      const GLuint dp = gpu_->display->id();
      gl.ProgramUniform1i(dp, gpu_->display->uniform("image0"), 0);
      gl.ProgramUniform1f(dp, gpu_->display->uniform("exposure_scale"), static_cast<float>(std::exp2(s.exposure)));
    }
  }

  // Dome: the baked geodesic sphere (its .drc).
  io::DecodedMesh dome = io::decodeDraco(readFile(fileOf(assets, s.sky.dome, 0, "dome")), "dome");
  gpu_->dome.upload(gl, &dome.mesh.positions[0].x, dome.mesh.positions.size() * 3, 3, dome.mesh.indices);
  // Terrain: the heightmap as an R32F texture, drawn through the quadtree LOD.
  io::Heightmap height = io::readHeightmap(fileOf(assets, s.terrain.heightmap, 0, "heightmap"));
  gl.CreateTextures(GL_TEXTURE_2D, 1, &gpu_->heights);
  gl.TextureStorage2D(gpu_->heights, 1, GL_R32F, height.width, height.height);
  gl.TextureSubImage2D(gpu_->heights, 0, 0, 0, height.width, height.height, GL_RED, GL_FLOAT, height.z.data());
  const auto [lo_it, hi_it] = std::minmax_element(height.z.begin(), height.z.end());
  gpu_->lod = std::make_unique<scene::TerrainLod>(height.width, height.height, height.texel_size, *lo_it, *hi_it, s.terrain.stride, s.terrain.grid, s.terrain.lod_distance);
  uploadPatchGrid(gpu_->full, gl, s.terrain.grid, s.terrain.grid);
  uploadPatchGrid(gpu_->quadrant, gl, s.terrain.grid, s.terrain.grid / 2);

  gpu_->gradient = gl::texture2D(gl, io::readExr(fileOf(assets, s.sky.gradient, 0, "sky gradient")), {"R", "G", "B", "A"}, GL_RGBA16F,
                             GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
  const auto& star_files = assets.at(s.sky.stars);
  if (star_files.size() < 2) throw runtimeError(fmt::format("the star asset {} has no equirect map: set equirect_width > 0", s.sky.stars));
  gpu_->stars = gl::texture2D(gl, io::readExr(star_files[1]), {"R", "G", "B"}, GL_RGBA32F, GL_REPEAT, GL_CLAMP_TO_EDGE);
  gpu_->normals = gl::texture2D(gl, io::readExr(fileOf(assets, s.terrain.normal_map, 0, "normal map")), {"R", "G", "B"}, GL_RGBA16F,
                            GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
  gpu_->maps = scene::TerrainMaps{gpu_->heights, gpu_->normals, height.width, height.height, height.texel_size, *lo_it, *hi_it, s.terrain.stride};
  // Materials: the four layers as texture arrays (albedo and detail normals), mipmapped.
  std::vector<io::ExrPart> layers = io::readExrParts(fileOf(assets, s.terrain.materials, 0, "materials"));
  std::vector<const Image*> layer_images;
  for (const io::ExrPart& part : layers) layer_images.push_back(&part.image);
  gpu_->albedo = gl::textureArray(gl, layer_images, {"albedo.R", "albedo.G", "albedo.B"}, GL_RGBA16F);
  gpu_->detail = gl::textureArray(gl, layer_images, {"normal.X", "normal.Y", "normal.Z"}, GL_RGBA16F);
  // Layer heights (metres) and specular, from the heightmap's range and the materials' attributes.
  const GLuint tp = gpu_->terrain->id();
  const float hi = height.z.empty() ? 1.0f : std::max(1.0f, *std::max_element(height.z.begin(), height.z.end()));
  const float grass_start = 1.5f, grass_blend = 4.0f, snow_start = 0.8f * hi;
  gl.ProgramUniform4f(tp, gpu_->terrain->uniform("layer_start"), 0.0f, grass_start, 0.0f, snow_start);
  gl.ProgramUniform4f(tp, gpu_->terrain->uniform("layer_blending"), 1.0f, grass_blend, 1.0f, std::max(1.0f, 0.08f * hi));
  float spec[4] = {0, 0, 0, 0}, shine[4] = {8, 8, 8, 8};
  for (size_t i = 0; i < std::min<size_t>(4, layers.size()); ++i) {
    auto& a = layers[i].image.attributes;
    if (auto it = a.find("specular_intensity"); it != a.end() && std::holds_alternative<float>(it->second)) spec[i] = std::get<float>(it->second);
    if (auto it = a.find("shininess"); it != a.end() && std::holds_alternative<float>(it->second)) shine[i] = std::get<float>(it->second);
  }
  gl.ProgramUniform4f(tp, gpu_->terrain->uniform("layer_specular"), spec[0], spec[1], spec[2], spec[3]);
  gl.ProgramUniform4f(tp, gpu_->terrain->uniform("layer_shininess"), shine[0], shine[1], shine[2], shine[3]);
  gl.ProgramUniform1f(tp, gpu_->terrain->uniform("material_scale"), static_cast<float>(s.terrain.material_scale));
  gl.ProgramUniform1i(tp, gpu_->terrain->uniform("blinn"), s.terrain.blinn ? 1 : 0);
  gl.ProgramUniform1i(tp, gpu_->terrain->uniform("normal_map"), 0);
  scene::setTerrainUniforms(gl, *gpu_->terrain, gpu_->maps, 6);
  gl.ProgramUniform1i(tp, gpu_->terrain->uniform("albedo"), 1);
  gl.ProgramUniform1i(tp, gpu_->terrain->uniform("detail"), 2);
  const GLuint sp = gpu_->sky->id();
  gl.ProgramUniform1i(sp, gpu_->sky->uniform("gradient"), 3);
  gl.ProgramUniform1i(sp, gpu_->sky->uniform("stars"), 4);
  gl.ProgramUniform1f(sp, gpu_->sky->uniform("sky_intensity"), static_cast<float>(s.sky.intensity));
  gl.ProgramUniform1f(sp, gpu_->sky->uniform("star_exposure"), static_cast<float>(s.sky.star_exposure));
  // Clouds: the volume's first channel (report: Y density; nubis: R, Perlin-Worley) as a 3D texture.
  gl.ProgramUniform1i(sp, gpu_->sky->uniform("clouds"), 5);
  gl.ProgramUniform1f(sp, gpu_->sky->uniform("cloud_amount"), s.sky.clouds.empty() ? 0.0f : 1.0f);
  if (!s.sky.clouds.empty()) {
    std::vector<io::ExrPart> slices = io::readExrParts(fileOf(assets, s.sky.clouds, 0, "clouds"));
    const int w = slices.at(0).image.width, h = slices.at(0).image.height, d = static_cast<int>(slices.size());
    std::vector<float> voxels;
    voxels.reserve(static_cast<size_t>(w) * h * d);
    for (const io::ExrPart& slice : slices) {
      const size_t nc = slice.image.channelCount();
      for (size_t p = 0; p < slice.image.pixelCount(); ++p) voxels.push_back(slice.image.pixels[p * nc]);
    }
    gl.CreateTextures(GL_TEXTURE_3D, 1, &gpu_->clouds);
    gl.TextureStorage3D(gpu_->clouds, 1, GL_R16F, w, h, d);
    gl.TextureSubImage3D(gpu_->clouds, 0, 0, 0, 0, w, h, d, GL_RED, GL_FLOAT, voxels.data());
    for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) gl.TextureParameteri(gpu_->clouds, wrap, GL_REPEAT);
    gl.TextureParameteri(gpu_->clouds, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TextureParameteri(gpu_->clouds, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.ProgramUniform1f(sp, gpu_->sky->uniform("cloud_height"), static_cast<float>(s.sky.cloud_height));
    gl.ProgramUniform1f(sp, gpu_->sky->uniform("cloud_scale"), static_cast<float>(s.sky.cloud_scale));
    gl.ProgramUniform1f(sp, gpu_->sky->uniform("cloud_cover"), static_cast<float>(s.sky.cloud_cover));
    gl.ProgramUniform1f(sp, gpu_->sky->uniform("cloud_softness"), static_cast<float>(s.sky.cloud_softness));
  }
  // Grass where the terrain is grass: from halfway into the grass layer's blend to where snow begins.
  if (!s.grass.texture.empty()) {
    const Image blades = io::readExr(fileOf(assets, s.grass.texture, 0, "grass"));
    gpu_->grass = std::make_unique<scene::GrassPass>(context, s.grass, static_cast<uint64_t>(s.sky.wind.seed), blades, gpu_->maps,
                                              grass_start + 0.5 * grass_blend, snow_start, shader_dir);
  }
  if (!s.water.normals.empty()) {
    std::vector<io::ExrPart> frames = io::readExrParts(fileOf(assets, s.water.normals, 0, "water normals"));
    std::vector<const Image*> images;
    for (const io::ExrPart& f : frames) images.push_back(&f.image);
    gpu_->water = std::make_unique<scene::WaterPass>(context, s.water, images, gpu_->maps, s.width, s.height, shader_dir);
  }
  if (!s.post.empty()) {
    gpu_->post = std::make_unique<post::PostStack>(context, s.post, s.width, s.height, shader_dir);
    gl.CreateTextures(GL_TEXTURE_2D, 1, &gpu_->frame_depth);
    gl.TextureStorage2D(gpu_->frame_depth, 1, GL_DEPTH_COMPONENT32F, s.width, s.height);
    gl.TextureParameteri(gpu_->frame_depth, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TextureParameteri(gpu_->frame_depth, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TextureParameteri(gpu_->frame_depth, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TextureParameteri(gpu_->frame_depth, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  context.check("renderer set-up");
}

Renderer::~Renderer() = default;

bool Renderer::displaysOnGpu() const { return gpu_->display != nullptr; }

namespace {


}  // namespace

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
    o[4] = d >= 1.0 ? 65504.0f : static_cast<float>(kNear * kFar / (kFar - d * (kFar - kNear)));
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

RenderedFrame Renderer::render(int frame, int samples, const std::function<void(int)>& on_sample) {
  const gl::GlApi& gl = context_.gl();
  const RenderSettings& s = settings_;
  const double aspect = static_cast<double>(s.width) / s.height;
  // The frame's own instant (its attributes, the AOVs' reference).
  const sequence::TimeOfDay frame_time = s.timeline.at(frame);
  const light::Sun frame_sun = light::sunAt(s.sun, frame_time);
  const sequence::CameraPose frame_pose = gpu_->camera->at(static_cast<double>(frame));
  const glm::dmat4 frame_view = viewOf(frame_pose), frame_proj = projectionOf(frame_pose, aspect);
  samples = std::max(samples, 1);
  if (samples > 1 && !gpu_->accumulation) gpu_->accumulation = std::make_unique<gl::Framebuffer>(context_, s.width, s.height, GL_RGBA32F, false);
  std::vector<float> depth;
  size_t triangles = 0, patch_count = 0;
  const auto clock_start = std::chrono::steady_clock::now();
  timing_ = gl::FrameTiming{};
  // What a sample sees, at its own time: everything animated (camera, sun, clouds, wind, water)
  // is evaluated there, so all of it blurs. The passes below read these.
  sequence::TimeOfDay time;
  light::Sun sun;
  sequence::CameraPose pose;
  sequence::WindState wind{};
  double seconds = 0;
  glm::dvec3 eye{0.0};  // of the sample's view (on the lens)
  std::vector<scene::LodPatch> patches;
  const scene::TerrainLod& lod = *gpu_->lod;
  // A full-screen pass reading `texture` (unit 0) into the bound target.
  auto fullScreen = [&](const gl::Program& program, GLuint texture) {
    gl.Disable(GL_DEPTH_TEST);
    gl.DepthMask(GL_FALSE);
    gl.UseProgram(program.id());
    gl.BindTextureUnit(0, texture);
    gl.BindVertexArray(gpu_->empty_vao);
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
  };
  // The sky into the bound target (cleared first), at the far plane, without depth.
  auto drawSky = [&](const glm::dmat4& v, const glm::dmat4& p) {
    gl.DepthMask(GL_TRUE);  // the clear obeys the mask; full-screen passes leave it off
    gl.ClearColor(0, 0, 0, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.Disable(GL_DEPTH_TEST);
    gl.DepthMask(GL_FALSE);
    const glm::mat4 rotation_projection(p * glm::dmat4(glm::dmat3(v)));
    const GLuint sp = gpu_->sky->id();
    gl.UseProgram(sp);
    gl.ProgramUniformMatrix4fv(sp, gpu_->sky->uniform("rotation_projection"), 1, GL_FALSE, glm::value_ptr(rotation_projection));
    scene::setLightUniforms(gl, *gpu_->sky, sun, eye);
    gl.ProgramUniform1f(sp, gpu_->sky->uniform("sun_u"), static_cast<float>(gradientU(sun.elevation_deg)));
    gl.ProgramUniform3f(sp, gpu_->sky->uniform("cloud_offset"), static_cast<float>(wind.offset.x), static_cast<float>(wind.offset.y),
                        static_cast<float>(std::fmod(seconds / s.sky.cloud_period, 1.0)));
    gl.BindTextureUnit(3, gpu_->gradient);
    gl.BindTextureUnit(4, gpu_->stars);
    if (gpu_->clouds) gl.BindTextureUnit(5, gpu_->clouds);
    gpu_->dome.draw();
  };
  // The terrain's patches into the bound target, kept where dot((world, 1), clip) >= 0.
  auto drawTerrain = [&](const glm::mat4& view_projection, const glm::vec4& clip) {
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthMask(GL_TRUE);
    gl.DepthFunc(GL_LESS);
    const GLuint tp = gpu_->terrain->id();
    gl.UseProgram(tp);
    gl.ProgramUniformMatrix4fv(tp, gpu_->terrain->uniform("view_projection"), 1, GL_FALSE, glm::value_ptr(view_projection));
    gl.ProgramUniform4f(tp, gpu_->terrain->uniform("clip_plane"), clip.x, clip.y, clip.z, clip.w);
    scene::setLightUniforms(gl, *gpu_->terrain, sun, eye);
    gl.BindTextureUnit(0, gpu_->normals);
    gl.BindTextureUnit(1, gpu_->albedo);
    gl.BindTextureUnit(2, gpu_->detail);
    gl.BindTextureUnit(6, gpu_->heights);
    const GLint origin = gpu_->terrain->uniform("patch_origin"), quad = gpu_->terrain->uniform("quad_texels"), level = gpu_->terrain->uniform("level");
    gl.ProgramUniform1i(tp, gpu_->terrain->uniform("top_level"), lod.levels() - 1);
    gl.ProgramUniform1f(tp, gpu_->terrain->uniform("lod_distance"), static_cast<float>(lod.range(0)));
    triangles = 0;
    patch_count = patches.size();
    for (const scene::LodPatch& lp : patches) {
      gl.ProgramUniform2f(tp, origin, static_cast<float>(lp.x), static_cast<float>(lp.z));
      gl.ProgramUniform1f(tp, quad, static_cast<float>(lod.stride() << lp.level));
      gl.ProgramUniform1i(tp, level, lp.level);
      (lp.quads == lod.grid() ? gpu_->full : gpu_->quadrant).draw();
      triangles += static_cast<size_t>(2 * lp.quads * lp.quads + 8 * lp.quads);
    }
  };
  const std::vector<sequence::FrameSample> schedule = sequence::frameSamples(samples, s.shutter, s.lens);
  for (int sample = 0; sample < samples; ++sample) {
  if (on_sample) on_sample(sample);
  const sequence::FrameSample& fs = schedule[static_cast<size_t>(sample)];
  const double t = static_cast<double>(frame) + fs.time;
  time = s.timeline.at(t);
  sun = light::sunAt(s.sun, time);
  pose = gpu_->camera->at(t);
  seconds = time.seconds;
  wind = sequence::windAt(s.sky.wind, seconds);
  // The LOD follows the pinhole eye in every view (the lens samples and the reflection too).
  patches = lod.select(pose.position);
  const glm::dmat4 pinhole = viewOf(pose);
  glm::dmat4 view = pinhole, p = projectionOf(pose, aspect);
  if (s.lens.f_stop > 0) {
    const double radius = sequence::apertureRadius(sequence::focalLengthMm(pose.fov_deg, aspect, s.lens.sensor_width), s.lens.f_stop);
    sequence::lensView(pinhole, p, radius * fs.lens, pose.focus > 0 ? pose.focus : s.lens.focus_distance, view, p);
  }
  p = sequence::shiftedProjection(p, 2.0 * fs.pixel.x / s.width, 2.0 * fs.pixel.y / s.height);
  scene::PassView pass_view;
  pass_view.view = view;
  pass_view.projection = p;
  pass_view.eye = eye = glm::dvec3(glm::inverse(view)[3]);
  pass_view.placement_eye = pose.position;
  pass_view.forward = pose.orientation * glm::dvec3(0.0, 0.0, -1.0);
  pass_view.seconds = seconds;
  pass_view.sun = sun;
  pass_view.wind = wind;
  gl::PassClock clock(gl, gpu_->stamps, Gpu::kMaxPasses);
  if (gpu_->water) {
    // The scene mirrored about the water plane, above it only (the reflection's handedness flips:
    // nothing here is culled by winding).
    clock.begin("reflection");
    gpu_->water->reflection().bind();
    const glm::dmat4 mirrored = scene::mirroredView(view, s.water.level);
    drawSky(mirrored, p);
    gl.Enable(GL_CLIP_DISTANCE0);
    drawTerrain(glm::mat4(p * mirrored), glm::vec4(0.0f, 1.0f, 0.0f, -static_cast<float>(s.water.level)));
    gl.Disable(GL_CLIP_DISTANCE0);
    clock.end();
  }
  clock.begin("sky");
  gpu_->fb->bind();
  drawSky(view, p);
  clock.end();
  clock.begin("terrain");
  drawTerrain(glm::mat4(p * view), glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  clock.end();
  if (gpu_->grass) {
    clock.begin("grass");
    gpu_->grass->draw(pass_view);
    clock.end();
  }
  if (gpu_->water) {
    clock.begin("water");
    gpu_->water->draw(pass_view);
    clock.end();
  }
  if (sample == 0 && gpu_->post) {
    gl.CopyImageSubData(gpu_->fb->depthTexture(), GL_TEXTURE_2D, 0, 0, 0, 0, gpu_->frame_depth, GL_TEXTURE_2D, 0, 0, 0, 0, s.width, s.height, 1);
  }
  if (sample == 0 && gpu_->motion) {
    // Motion vectors from this (pinhole, frame-time) sample's depth, toward the next and the
    // previous frame's cameras.
    clock.begin("motion");
    auto viewProjectionAt = [&](double frame_number) {
      const sequence::CameraPose c = gpu_->camera->at(frame_number);
      return glm::mat4(projectionOf(c, aspect) * viewOf(c));
    };
    const gl::Program& mp = *gpu_->motion;
    const glm::mat4 inverse_vp = glm::inverse(glm::mat4(frame_proj * frame_view)), next = viewProjectionAt(frame + 1.0),
                    previous = viewProjectionAt(frame - 1.0);
    gl.ProgramUniformMatrix4fv(mp.id(), mp.uniform("inverse_view_projection"), 1, GL_FALSE, glm::value_ptr(inverse_vp));
    gl.ProgramUniformMatrix4fv(mp.id(), mp.uniform("next_view_projection"), 1, GL_FALSE, glm::value_ptr(next));
    gl.ProgramUniformMatrix4fv(mp.id(), mp.uniform("previous_view_projection"), 1, GL_FALSE, glm::value_ptr(previous));
    const glm::vec3 e(frame_pose.position);
    gl.ProgramUniform3f(mp.id(), mp.uniform("camera_position"), e.x, e.y, e.z);
    gpu_->motion_fb->bind();
    fullScreen(mp, gpu_->fb->depthTexture());
    clock.end();
  }
  if (samples > 1) {
    clock.begin("accumulate");
    gpu_->accumulation->bind();
    if (sample == 0) {
      gl.ClearColor(0, 0, 0, 0);
      gl.Clear(GL_COLOR_BUFFER_BIT);
    }
    gl.Enable(GL_BLEND);
    gl.BlendFunc(GL_ONE, GL_ONE);
    gl.ProgramUniform1f(gpu_->accumulate->id(), gpu_->accumulate->uniform("weight"), 1.0f / static_cast<float>(samples));
    fullScreen(*gpu_->accumulate, gpu_->fb->colorTexture());
    gl.Disable(GL_BLEND);
    clock.end();
  }
  context_.check("frame");
  clock.addTo(timing_);
  if (sample == 0) {
    const auto read_start = std::chrono::steady_clock::now();
    depth = gpu_->fb->readDepth();
    timing_.readback_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - read_start).count();
  }
  }
  const gl::Framebuffer* accumulated = samples > 1 ? gpu_->accumulation.get() : gpu_->fb.get();
  if (gpu_->post) {
    gl::PassClock clock(gl, gpu_->stamps, Gpu::kMaxPasses);
    accumulated = &gpu_->post->apply(*accumulated, gpu_->frame_depth, frame_time.seconds, s.timeline.frameSeconds(), kNear, kFar, clock);
    clock.addTo(timing_);
  }
  const gl::Framebuffer& result = *accumulated;
  RenderedFrame out;
  if (gpu_->display) {
    gl::PassClock clock(gl, gpu_->stamps, Gpu::kMaxPasses);
    clock.begin("display");
    gpu_->display_fb->bind();
    fullScreen(*gpu_->display, result.colorTexture());
    clock.end();
    context_.check("display preview");
    clock.addTo(timing_);
  }
  const auto read_start = std::chrono::steady_clock::now();
  out.rgba = result.readColor();
  if (gpu_->motion) out.motion = gpu_->motion_fb->readColor();
  if (gpu_->display) out.display = gpu_->display_fb->readBytes();
  timing_.readback_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - read_start).count();
  out.width = s.width;
  out.height = s.height;
  out.blender_names = s.blender_aov_names;
  out.depth = std::move(depth);

  auto& attributes = out.attributes;
  const sequence::WindState frame_wind = sequence::windAt(s.sky.wind, frame_time.seconds);
  attributes["frame"] = frame;
  attributes["terrain_patches"] = static_cast<int>(patch_count);
  attributes["samples"] = samples;
  attributes["terrain_triangles"] = static_cast<int>(triangles);
  if (frame_time.utc_seconds) {
    attributes["utc"] = sequence::formatUtc(*frame_time.utc_seconds);
    // Local mean solar time at the observer's longitude.
    attributes["time_of_day"] = static_cast<float>(std::fmod(frame_time.hours + s.sun.observer.longitude_deg / 15.0 + 48.0, 24.0));
  } else {
    attributes["time_of_day"] = static_cast<float>(std::fmod(frame_time.hours, 24.0));
  }
  attributes["sun_elevation"] = static_cast<float>(frame_sun.elevation_deg);
  attributes["sun_azimuth"] = static_cast<float>(frame_sun.azimuth_deg);
  if (!s.sky.clouds.empty()) attributes["wind_direction"] = static_cast<float>(frame_wind.angle_deg);
  attributes["sun_direction"] = fmt::format("{:.6f} {:.6f} {:.6f}", frame_sun.direction.x, frame_sun.direction.y, frame_sun.direction.z);
  // EXR's standard matrices use row vectors (p' = p M): store the transposes of GL's column-vector ones.
  // glm's m[c][r] is column c, row r of the GL matrix, i.e. row c, column r of its transpose.
  auto rowMajor = [](const glm::dmat4& m) {
    std::array<float, 16> rows{};
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) rows[static_cast<size_t>(r * 4 + c)] = static_cast<float>(m[r][c]);
    }
    return rows;
  };
  out.matrices["worldToCamera"] = rowMajor(frame_view);
  out.matrices["worldToNDC"] = rowMajor(frame_proj * frame_view);
  timing_.total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - clock_start).count();
  return out;
}

}  // namespace dusk::render
