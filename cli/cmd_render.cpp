// dusk render [SCENE.yaml]: bakes what the scene's render section needs, renders its frames on a
// headless GL context and writes them (EXR, and PNG previews) on a background thread.
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <regex>
#include <set>
#include <thread>

#include "dusk/error.h"
#include "dusk/frames.h"
#include "dusk/hash.h"
#include "dusk/version.h"
#include "dusk/io/exr_io.h"
#include "dusk/io/image_io.h"
#include "commands.h"
#include "dusk/output/preview.h"
#include "dusk/render/renderer.h"

namespace dusk::cli {

namespace fs = std::filesystem;

void addRenderCommand(CLI::App& app, RenderOptions& o) {
  CLI::App* cmd = app.add_subcommand("render", "render the scene's time-lapse to scene-linear EXR frames (and previews) on a headless GL context");
  cmd->add_option("scene", o.scene, "scene file (YAML); default: the built-in configs/island.yaml");
  cmd->add_option("--frames", o.frames, "render only these frames: A-B, A-BxS or N");
  cmd->add_option("--resolution", o.resolution, "WxH, overriding the scene's resolution");
  cmd->add_option("--gl", o.gl, "GL backend: osmesa (default) or egl")->check(CLI::IsMember({"osmesa", "egl"}));
  cmd->add_option("--shader-dir", o.shader_dir, "read the shaders from this directory instead of the built-in ones");
  cmd->add_flag("--resume", o.resume, "skip frames whose outputs exist and read completely");
  cmd->add_option("--samples", o.samples, "renders per frame, averaged (sub-pixel jitter: anti-aliasing); default: the scene's render.samples")
      ->check(CLI::Range(1, 256));
}

namespace {

struct Job {
  int frame;
  render::RenderedFrame frame_images;
};

// Writes frames (EXR, then the preview) on its own thread, each file atomically.
class FrameWriter {
 public:
  // gpu_previews: the renderer makes the previews; otherwise the writer applies OpenColorIO.
  FrameWriter(const render::RenderSettings& s, std::map<std::string, ImageAttribute> common, bool gpu_previews)
      : settings_(s), common_(std::move(common)) {
    if (s.preview && !gpu_previews) preview_ = std::make_unique<output::Preview>(s.view);
    // Two writers: encoding a frame (ZIP and PNG deflate) costs about as much as rendering one.
    for (int i = 0; i < 2; ++i) threads_.emplace_back([this] { run(); });
  }
  ~FrameWriter() { stop(); }  // never throws; finish() reports errors
  void push(Job job) {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return queue_.size() < 2 || error_; });  // bounded: at most two frames waiting
    if (error_) std::rethrow_exception(error_);
    queue_.push_back(std::move(job));
    ready_.notify_all();
  }
  // Waits for every queued frame; rethrows the first write error.
  void finish() {
    stop();
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  void stop() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
      ready_.notify_all();
    }
    for (std::thread& t : threads_) {
      if (t.joinable()) t.join();
    }
  }
  void run() {
    for (;;) {
      Job job;
      {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [&] { return !queue_.empty() || done_; });
        if (queue_.empty()) return;
        job = std::move(queue_.front());
        queue_.pop_front();
        ready_.notify_all();
      }
      try {
        write(job);
      } catch (...) {
        std::lock_guard lock(mutex_);
        error_ = std::current_exception();
        queue_.clear();
        ready_.notify_all();
        return;
      }
    }
  }
  void write(Job& job) {
    Image scene = job.frame_images.scene();
    for (const auto& [k, v] : common_) scene.attributes[k] = v;
    io::ExrOptions half;
    half.half = true;
    half.compression = "zip";
    half.zip_level = 4;  // a little larger than the default 6, much faster to write
    io::writeExr(settings_.output.name(job.frame), scene, half);
    if (!settings_.preview) return;
    io::ImageWriteOptions eight;
    eight.bits = 8;
    eight.level = 3;
    if (std::optional<Image> display = job.frame_images.preview()) {
      io::writeImage(settings_.preview->name(job.frame), *display, eight);
    } else {
      // The frame's colour, whatever the EXR's channel names, with the preview exposure.
      Image linear;
      linear.width = scene.width;
      linear.height = scene.height;
      linear.channels = {"R", "G", "B", "A"};
      linear.pixels = job.frame_images.rgba;
      const float k = static_cast<float>(std::exp2(settings_.exposure));
      for (size_t p = 0; p < linear.pixelCount(); ++p) {
        for (int c = 0; c < 3; ++c) linear.pixels[p * 4 + c] *= k;
        linear.pixels[p * 4 + 3] = 1.0f;
      }
      io::writeImage(settings_.preview->name(job.frame), preview_->apply(linear), eight);
    }
  }
  const render::RenderSettings& settings_;
  std::map<std::string, ImageAttribute> common_;
  std::unique_ptr<output::Preview> preview_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Job> queue_;
  bool done_ = false;
  std::exception_ptr error_;
  std::vector<std::thread> threads_;
};

bool complete(const render::RenderSettings& s, int frame) {
  std::error_code ec;
  if (!fs::exists(s.output.name(frame), ec)) return false;
  if (s.preview && !fs::exists(s.preview->name(frame), ec)) return false;
  try {
    io::readExr(s.output.name(frame));
    if (s.preview) io::readImage(s.preview->name(frame));
    return true;
  } catch (const Error&) {
    return false;
  }
}

}  // namespace

int runRender(const GlobalOptions& global, const RenderOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ConfigDocument doc = options.scene ? loadConfigFile(*options.scene) : bake::defaultScene();
  bake::BakeScene scene = bake::readBakeScene(doc, kOtherSections);
  render::RenderSettings s = render::readRenderSettings(doc, scene);
  if (!options.resolution.empty()) {
    static const std::regex kRes("([0-9]{1,5})x([0-9]{1,5})");
    std::smatch m;
    if (!std::regex_match(options.resolution, m, kRes)) throw usageError(fmt::format("--resolution {}: expected WxH, e.g. 320x180", options.resolution));
    s.width = std::stoi(m[1].str());
    s.height = std::stoi(m[2].str());
    if (s.width < 16 || s.height < 16) throw usageError("--resolution: at least 16x16");
  }
  const int samples = options.samples > 0 ? options.samples : s.samples;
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
  std::vector<long> frames;
  if (options.frames.empty()) {
    for (int f = 0; f < s.timeline.frames(); ++f) frames.push_back(f);
  } else {
    frames = parseFrameRange(options.frames, "--frames");
    if (frames.back() >= s.timeline.frames()) throw usageError(fmt::format("--frames {}: the sequence has frames 0-{}", options.frames, s.timeline.frames() - 1));
  }
  if (s.preview) output::Preview check(s.view);  // a bad view is a usage error before any work

  // Bake what the render needs (cached assets are only checked).
  std::vector<std::string> needed = {s.sky.dome, s.sky.gradient, s.sky.stars, s.terrain.heightmap, s.terrain.normal_map, s.terrain.materials};
  for (const std::string* optional : {&s.sky.clouds, &s.grass.texture, &s.water.normals}) {
    if (!optional->empty()) needed.push_back(*optional);
  }
  const std::vector<size_t> order = bake::bakeOrder(scene, needed);
  store::AssetStore store(global.cache ? *global.cache : store::defaultCacheDir());
  std::vector<store::StoreEntry> entries;
  {
    Progress progress(ProgressMode::kOff, order.size());  // the render progress line follows
    entries = bake::bakeAll(store, scene, order, false, global.effectiveJobs(), progress);
  }
  render::AssetFiles files;
  for (size_t k = 0; k < order.size(); ++k) {
    for (const auto& f : entries[k].files) files[scene.assets[order[k]].name].push_back(f.path);
  }
  for (const FramePattern* p : {&s.output, s.preview ? &*s.preview : nullptr}) {
    if (!p) continue;
    fs::path dir = fs::path(p->name(0)).parent_path();
    std::error_code ec;
    if (!dir.empty()) fs::create_directories(dir, ec);
    if (ec) throw runtimeError(fmt::format("cannot create the output directory {}: {}", dir.string(), ec.message()));
  }

  auto context = gl::GlContext::create(gl::parseGlBackend(options.gl));
  render::Renderer renderer(*context, s, files, options.shader_dir);
  std::map<std::string, ImageAttribute> common = {{"dusk_version", std::string(kVersion)},
                                                  {"config_xxh3", hashBytes(doc.text).hex()},
                                                  {"gl_renderer", context->info().renderer}};
  FrameWriter writer(s, common, renderer.displaysOnGpu());
  Progress progress(progressModeFor(global.progress, global.quiet, ::isatty(STDERR_FILENO) == 1), frames.size());
  size_t rendered = 0, skipped = 0;
  double render_seconds = 0;
  const auto sequence_start = std::chrono::steady_clock::now();
  gl::FrameTiming timing;  // summed over the rendered frames
  for (long f : frames) {
    const std::string name = fmt::format("frame {}", f);
    if (options.resume && complete(s, static_cast<int>(f))) {
      ++skipped;
      progress.finished(name, "exists");
      continue;
    }
    progress.started(name);
    const auto t0 = std::chrono::steady_clock::now();
    auto on_sample = [&](int k) {
      if (samples > 1) progress.started(fmt::format("{}, sample {}/{}", name, k + 1, samples));
    };
    render::RenderedFrame img = renderer.render(static_cast<int>(f), samples, on_sample);
    render_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++rendered;
    timing += renderer.timing();
    writer.push({static_cast<int>(f), std::move(img)});
    const double per = render_seconds / static_cast<double>(rendered);
    progress.finished(name, fmt::format("{} (ETA {})", formatSeconds(per), formatSeconds(per * static_cast<double>(frames.size() - rendered - skipped))));
  }
  writer.finish();
  // From the first frame's render to the last file written: with writing fully overlapped, the
  // sum of the render times plus the last frame's write.
  const double sequence_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sequence_start).count();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (global.json) {
    nlohmann::ordered_json out = {{"frames", rendered}, {"skipped", skipped}, {"seconds", seconds}, {"render_seconds", render_seconds},
                          {"sequence_seconds", sequence_seconds},
                          {"output", s.output.name(0)}, {"resolution", {s.width, s.height}}, {"gl", context->info().renderer}};
    const double n = std::max<double>(1.0, static_cast<double>(rendered));
    nlohmann::ordered_json passes = nlohmann::ordered_json::object();  // in the order they run
    for (const auto& [name, t] : timing.passes) passes[name] = {{"gl", t.gl_ms / n}, {"wall", t.wall_ms / n}};
    out["per_frame_ms"] = {{"passes", passes}, {"readback", timing.readback_ms / n}, {"cpu", timing.cpuMs() / n}, {"total", timing.total_ms / n}};
    std::fputs((out.dump(2) + "\n").c_str(), stdout);
  } else if (!global.quiet) {
    std::fputs(fmt::format("{} frames rendered{} at {}x{} in {} ({} per frame on {}); {}\n", rendered,
                           skipped ? fmt::format(", {} existing skipped", skipped) : "", s.width, s.height, formatSeconds(seconds),
                           formatSeconds(rendered ? render_seconds / static_cast<double>(rendered) : 0.0), context->info().renderer,
                           s.output.prefix + "*" + s.output.suffix).c_str(), stdout);
  }
  return 0;
}

}  // namespace dusk::cli
