// dusk info FILE [--verify] [--json]: what an image (EXR, or PNG/TIFF/JPEG/... through OpenImageIO),
// Draco or glTF binary file holds; --verify reads every pixel too, so a truncated file whose header
// is intact fails.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>

#include "dusk/error.h"
#include "dusk/io/exr_io.h"
#include "dusk/io/gltf.h"
#include "dusk/io/image_io.h"
#ifdef DUSK_HAVE_RENDER
#include "dusk/gl/context.h"
#endif
#include "commands.h"

namespace dusk::cli {

namespace fs = std::filesystem;

void addInfoCommand(CLI::App& app, InfoOptions& options) {
  CLI::App* cmd = app.add_subcommand("info", "describe an image (.exr, .png, .tif, .jpg, ...), .drc or .glb file (resolution, channels, attributes; counts, bounds), or the OpenGL context (--gl)");
  cmd->add_option("file", options.file, "the file to describe");
  cmd->add_flag("--verify", options.verify, "read every pixel too (exit 1 when the file is truncated or damaged past its header)");
  options.gl_option = cmd->add_option("--gl", options.gl, "print the OpenGL vendor, renderer and version of a headless context: osmesa (default) or egl")
                          ->expected(0, 1);
}

namespace {

enum class Kind { kExr, kDraco, kGlb, kOther };

Kind sniff(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw runtimeError(fmt::format("cannot read {}: {}", path.string(), std::strerror(errno)));
  if (io::isExrFile(path)) return Kind::kExr;
  char magic[5] = {};
  in.read(magic, 5);
  if (in.gcount() >= 5 && std::string_view(magic, 5) == "DRACO") return Kind::kDraco;
  if (in.gcount() >= 4 && std::string_view(magic, 4) == "glTF") return Kind::kGlb;
  return Kind::kOther;
}

void print(const nlohmann::json& out) { std::fputs((out.dump(2) + "\n").c_str(), stdout); }

int exrInfo(const GlobalOptions& global, const fs::path& path, bool verify) {
  std::vector<io::ExrPartInfo> parts = io::inspectExr(path);
  if (verify) io::readExrParts(path);
  if (global.json) {
    nlohmann::json jparts = nlohmann::json::array();
    for (const auto& p : parts) {
      jparts.push_back({{"name", p.name}, {"width", p.width}, {"height", p.height}, {"x", p.x}, {"y", p.y},
                        {"channels", p.channels}, {"compression", p.compression}, {"tiled", p.tiled},
                        {"attributes", p.dusk_attributes}});
    }
    nlohmann::json out = {{"file", path.string()}, {"format", "openexr"}, {"bytes", fs::file_size(path)}, {"parts", jparts}};
    if (verify) out["verified"] = true;
    print(out);
    return 0;
  }
  std::string text = fmt::format("{}: OpenEXR, {} part{}, {}\n", path.string(), parts.size(), parts.size() == 1 ? "" : "s",
                                 formatBytes(fs::file_size(path)));
  for (size_t i = 0; i < parts.size(); ++i) {
    const auto& p = parts[i];
    text += fmt::format("part {}{}: {}x{}{}, {}, {} compression\n", i, p.name.empty() ? "" : fmt::format(" \"{}\"", p.name),
                        p.width, p.height, (p.x || p.y) ? fmt::format(" at ({}, {})", p.x, p.y) : "",
                        p.tiled ? "tiled" : "scanline", p.compression);
    text += fmt::format("  channels: {}\n", fmt::join(p.channels, ", "));
    for (const auto& [k, v] : p.dusk_attributes) text += fmt::format("  {} = {}\n", k, v);
  }
  if (verify) text += fmt::format("verified: every pixel of {} part{} read\n", parts.size(), parts.size() == 1 ? "" : "s");
  std::fputs(text.c_str(), stdout);
  return 0;
}

int imageInfo(const GlobalOptions& global, const fs::path& path, bool verify) {
  io::ImageFileInfo info;
  try {
    info = io::inspectImage(path);
  } catch (const Error& e) {
    throw runtimeError(fmt::format("{}: not an image, Draco (.drc) or glTF binary (.glb) file ({})", path.string(), e.what()));
  }
  if (verify) io::readImage(path);
  if (global.json) {
    nlohmann::json out = {{"file", path.string()}, {"format", info.format}, {"bytes", fs::file_size(path)},
                          {"width", info.width}, {"height", info.height}, {"channels", info.channels},
                          {"pixel_type", info.pixel_type}, {"subimages", info.subimages}, {"attributes", info.attributes}};
    if (verify) out["verified"] = true;
    print(out);
    return 0;
  }
  std::string text = fmt::format("{}: {}, {}x{}, {} {}, {}\n", path.string(), info.format, info.width, info.height,
                                 info.channels.size() == 1 ? "1 channel" : fmt::format("{} channels", info.channels.size()),
                                 info.pixel_type, formatBytes(fs::file_size(path)));
  text += fmt::format("  channels: {}\n", fmt::join(info.channels, ", "));
  if (info.subimages > 1) text += fmt::format("  subimages: {}\n", info.subimages);
  for (const auto& [k, v] : info.attributes) text += fmt::format("  {} = {}\n", k, v);
  if (verify) text += "verified: every pixel read\n";
  std::fputs(text.c_str(), stdout);
  return 0;
}

// Mesh files are always read whole (the counts and bounds need every vertex): --verify adds nothing.
int meshInfo(const GlobalOptions& global, const fs::path& path, bool verify) {
  io::MeshFileInfo info = io::inspectMeshFile(path);
  const Bounds& b = info.bounds;
  if (global.json) {
    nlohmann::json out = {{"file", path.string()},
                          {"format", info.format},
                          {"compression", info.compression},
                          {"bytes", fs::file_size(path)},
                          {"vertices", info.vertices},
                          {"faces", info.faces},
                          {"attributes", info.attributes},
                          {"bounds", {{"min", {b.min.x, b.min.y, b.min.z}}, {"max", {b.max.x, b.max.y, b.max.z}}}}};
    if (verify) out["verified"] = true;
    print(out);
    return 0;
  }
  std::string text = fmt::format("{}: {} ({} compression), {}\n", path.string(), info.format == "glb" ? "glTF binary" : "Draco",
                                 info.compression, formatBytes(fs::file_size(path)));
  text += fmt::format("  vertices: {}\n  faces: {}\n  attributes: {}\n", info.vertices, info.faces, fmt::join(info.attributes, ", "));
  text += fmt::format("  bounds: min ({:.6g}, {:.6g}, {:.6g}) max ({:.6g}, {:.6g}, {:.6g})\n", b.min.x, b.min.y, b.min.z,
                      b.max.x, b.max.y, b.max.z);
  if (verify) text += "verified: every vertex read\n";
  std::fputs(text.c_str(), stdout);
  return 0;
}

}  // namespace

int glInfo(const GlobalOptions& global, const InfoOptions& options) {
#ifndef DUSK_HAVE_RENDER
  (void)global;
  (void)options;
  throw runtimeError("this dusk was built without the renderer (DUSK_BUILD_RENDER=OFF)");
#else
  gl::GlBackend backend = gl::parseGlBackend(options.gl.empty() || options.gl[0].empty() ? "osmesa" : options.gl[0]);
  gl::GlInfo info = gl::GlContext::create(backend)->info();
  if (global.json) {
    nlohmann::json out = {{"backend", info.backend}, {"platform", info.platform}, {"vendor", info.vendor},
                          {"renderer", info.renderer}, {"version", info.version}, {"glsl_version", info.glsl_version}};
    print(out);
  } else {
    std::fputs(fmt::format("backend: {} ({})\nvendor: {}\nrenderer: {}\nversion: {}\nGLSL: {}\n", info.backend, info.platform,
                           info.vendor, info.renderer, info.version, info.glsl_version).c_str(), stdout);
  }
  return 0;
#endif
}

int runInfo(const GlobalOptions& global, const InfoOptions& options) {
  if (options.gl_option && options.gl_option->count() > 0) return glInfo(global, options);
  if (options.file.empty()) throw usageError("info: give a FILE to describe, or --gl");
  switch (sniff(options.file)) {
    case Kind::kExr:
      return exrInfo(global, options.file, options.verify);
    case Kind::kDraco:
    case Kind::kGlb:
      return meshInfo(global, options.file, options.verify);
    case Kind::kOther:
      break;
  }
  return imageInfo(global, options.file, options.verify);
}

}  // namespace dusk::cli
