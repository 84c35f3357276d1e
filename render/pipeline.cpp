// The render pipeline. See pipeline.h.
#include "dusk/render/pipeline.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>

#include "dusk/atomic_file.h"
#include "dusk/bake/scheduler.h"
#include "dusk/error.h"
#include "dusk/hash.h"
#include "dusk/render/frame_writer.h"
#include "dusk/version.h"

namespace dusk::render {

namespace fs = std::filesystem;

namespace {

double secondsSince(std::chrono::steady_clock::time_point t) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count(); }

// What a user should know before a long render.
void warnAbout(const RenderSettings& s) {
  // Grass stands on the finest LOD level; where that level morphs toward the next (from 70% of its
  // range), the terrain drops away from the blades' roots.
  if (!s.grass.texture.empty() && 0.7 * s.terrain.lod_distance < 1.5 * s.grass.box) {
    spdlog::warn("grass reaches {:.0f} m from the camera but the terrain's finest LOD level starts morphing at {:.0f} m: grass may float "
                 "there; raise terrain.lod_distance to {:.0f} or lower grass.box",
                 1.5 * s.grass.box, 0.7 * s.terrain.lod_distance, std::ceil(1.5 * s.grass.box / 0.7));
  }
  for (const post::PostEffectSettings& e : s.post) {
    if (e.frameDependent()) {
      spdlog::warn("post effect {} depends on the previous frame: the frames render in order, and a frame range (or --resume) starts it "
                   "afresh at its first frame",
                   e.name);
    }
  }
}

// Bakes what the settings draw (cached assets are only checked): each asset's files by name.
AssetFiles bakeAssets(const RenderJob& job) {
  const std::vector<size_t> order = bake::bakeOrder(*job.scene, renderAssets(*job.settings));
  const store::AssetStore store(job.cache);
  std::vector<store::StoreEntry> entries;
  {
    Progress quiet(ProgressMode::kOff, order.size());  // the render's progress follows
    entries = bake::bakeAll(store, *job.scene, order, false, job.jobs, quiet);
  }
  AssetFiles files;
  for (size_t k = 0; k < order.size(); ++k) {
    for (const auto& f : entries[k].files) files[job.scene->assets[order[k]].name].push_back(f.path);
  }
  return files;
}

// Makes the output folders and checks that they take files (a read-only or unwritable folder is an
// error before any baking or GL work), and removes what killed renders left there.
void prepareOutputFolders(const RenderSettings& s) {
  for (const FramePattern* p : {&s.output, s.preview ? &*s.preview : nullptr}) {
    if (!p) continue;
    fs::path dir = fs::path(p->name(0)).parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw runtimeError(fmt::format("cannot create the output directory {}: {}", dir.string(), ec.message()));
    if (::access(dir.c_str(), W_OK) != 0) {
      throw runtimeError(fmt::format("cannot write in the output directory {}: {}", dir.string(), std::strerror(errno)));
    }
    sweepStaleTemps(dir);
  }
}

// Bytes per pixel of the frame's targets: the HDR target (RGBA32F + depth), the accumulation, the
// post stack's three ping-pong targets and its final image, the display and motion targets.
double targetBytesPerPixel(const RenderSettings& s) {
  double bytes = 16 + 4 + 16;
  if (!s.post.empty()) bytes += 4 * 16 + 4;
  if (s.preview) bytes += 4;
  if (s.motion_vectors) bytes += 16;
  if (!s.water.normals.empty()) bytes += (8 + 4) * s.water.reflection * s.water.reflection;
  return bytes;
}

double availableMemoryBytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kib = 0;
  while (meminfo >> key >> kib) {
    if (key == "MemAvailable:") return kib * 1024.0;
    meminfo.ignore(256, '\n');
  }
  return 0;  // unknown
}

}  // namespace

void checkFrameFits(const gl::GlContext& context, const RenderSettings& s) {
  GLint max_size = 0;
  context.gl().GetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  if (max_size > 0 && (s.width > max_size || s.height > max_size)) {
    throw runtimeError(fmt::format("a {}x{} frame does not fit {}: its targets are at most {}x{} pixels", s.width, s.height,
                                   context.info().renderer, max_size, max_size));
  }
  const bool software = context.info().renderer.find("llvmpipe") != std::string::npos || context.info().renderer.find("softpipe") != std::string::npos;
  // Mesa's software drivers keep a texture under 2 GiB: the RGBA32F targets (16 bytes a pixel).
  constexpr double kSoftwareTextureBytes = 2147483647.0;
  if (software && 16.0 * s.width * s.height > kSoftwareTextureBytes) {
    const double side = std::sqrt(kSoftwareTextureBytes / 16.0 * s.width / s.height);
    throw runtimeError(fmt::format("a {}x{} frame does not fit {}: one RGBA32F target holds at most 2 GiB; at this aspect ratio about {}x{} fits",
                                   s.width, s.height, context.info().renderer, static_cast<int>(side), static_cast<int>(side * s.height / s.width)));
  }
  const double need = targetBytesPerPixel(s) * s.width * s.height, have = availableMemoryBytes();
  if (software && have > 0 && need > 0.8 * have) {
    const double side = std::sqrt(0.8 * have / targetBytesPerPixel(s) * s.width / s.height);
    throw runtimeError(fmt::format("a {}x{} frame needs about {:.1f} GiB for its targets on {}, with {:.1f} GiB of memory available: "
                                   "at this aspect ratio about {}x{} fits",
                                   s.width, s.height, need / (1 << 30), context.info().renderer, have / (1 << 30), static_cast<int>(side),
                                   static_cast<int>(side * s.height / s.width)));
  }
}

std::vector<std::string> renderAssets(const RenderSettings& s) {
  std::vector<std::string> names = {s.sky.dome, s.sky.stars, s.terrain.heightmap, s.terrain.normal_map, s.terrain.materials};
  for (const std::string* optional : {&s.sky.gradient, &s.sky.clouds, &s.grass.texture, &s.water.normals, &s.sky.atmosphere}) {
    if (!optional->empty()) names.push_back(*optional);
  }
  return names;
}

RenderReport renderSequence(const RenderJob& job, Progress& progress) {
  const RenderSettings& s = *job.settings;
  warnAbout(s);
  if (s.preview) output::Preview check(s.view);  // a bad view is a usage error before any work
  prepareOutputFolders(s);
  const AssetFiles files = bakeAssets(job);

  auto context = gl::GlContext::create(job.backend);
  checkFrameFits(*context, s);
  Renderer renderer(*context, s, files, job.shader_dir);
  for (const auto& [name, io] : renderer.passes()) spdlog::debug("pass {}: {}", name, io);
  RenderReport report;
  report.gl_renderer = context->info().renderer;
  const std::map<std::string, ImageAttribute> common = {
      {"dusk_version", std::string(kVersion)}, {"config_xxh3", hashBytes(job.doc->text).hex()}, {"gl_renderer", report.gl_renderer}};
  FrameWriter writer(s, common, renderer.displaysOnGpu());
  const auto sequence_start = std::chrono::steady_clock::now();
  for (long f : job.frames) {
    const std::string name = fmt::format("frame {}", f);
    if (job.resume && FrameWriter::complete(s, static_cast<int>(f))) {
      ++report.skipped;
      progress.finished(name, "exists");
      continue;
    }
    progress.started(name);
    const auto t0 = std::chrono::steady_clock::now();
    auto on_sample = [&](int k) {
      if (job.samples > 1) progress.started(fmt::format("{}, sample {}/{}", name, k + 1, job.samples));
    };
    RenderedFrame frame = renderer.render(static_cast<int>(f), job.samples, on_sample);
    report.render_seconds += secondsSince(t0);
    ++report.rendered;
    report.timing += renderer.timing();
    writer.push(static_cast<int>(f), std::move(frame));
    const double per = report.render_seconds / static_cast<double>(report.rendered);
    const double left = static_cast<double>(job.frames.size() - report.rendered - report.skipped);
    progress.finished(name, fmt::format("{} (ETA {})", formatSeconds(per), formatSeconds(per * left)));
  }
  writer.finish();
  // From the first frame's render to the last file written: with writing fully overlapped, the
  // sum of the render times plus the last frame's write.
  report.sequence_seconds = secondsSince(sequence_start);
  return report;
}

}  // namespace dusk::render
