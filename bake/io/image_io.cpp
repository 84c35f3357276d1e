#include "dusk/io/image_io.h"

#include <dlfcn.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <mutex>

#include "dusk/atomic_file.h"
#include "dusk/error.h"
#include "dusk/io/exr_io.h"
#include "dusk/io/oiio_plugin.h"

namespace dusk::io {

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> pluginCandidates() {
  std::vector<fs::path> out;
  if (const char* dir = std::getenv("DUSK_PLUGIN_DIR"); dir && *dir) out.push_back(fs::path(dir) / "libdusk_oiio.so");
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    out.push_back(exe.parent_path() / "libdusk_oiio.so");
    out.push_back(exe.parent_path() / ".." / "lib" / "dusk" / "libdusk_oiio.so");
  }
#ifdef DUSK_BUILD_PLUGIN_DIR
  out.push_back(fs::path(DUSK_BUILD_PLUGIN_DIR) / "libdusk_oiio.so");
#endif
  return out;
}

const OiioPlugin& plugin() {
  static std::once_flag once;
  static const OiioPlugin* table = nullptr;
  static std::string failure;
  std::call_once(once, [] {
    std::vector<std::string> tried;
    for (const fs::path& candidate : pluginCandidates()) {
      std::error_code ec;
      if (!fs::is_regular_file(candidate, ec)) {
        tried.push_back(candidate.string());
        continue;
      }
      void* handle = ::dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        failure = fmt::format("cannot load {}: {}", candidate.string(), ::dlerror());
        return;
      }
      auto entry = reinterpret_cast<const OiioPlugin* (*)()>(::dlsym(handle, "dusk_oiio_plugin"));
      if (!entry || entry()->abi != kOiioPluginAbi) {
        failure = fmt::format("{} is not a matching dusk OpenImageIO module", candidate.string());
        return;
      }
      table = entry();
      return;
    }
    failure = fmt::format("dusk's OpenImageIO module libdusk_oiio.so was not found (looked in {}; set DUSK_PLUGIN_DIR)",
                          fmt::join(tried, ", "));
  });
  if (!table) throw runtimeError(failure);
  return *table;
}

std::string lowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

bool isExrFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[4] = {};
  in.read(reinterpret_cast<char*>(magic), 4);
  return in.gcount() == 4 && magic[0] == 0x76 && magic[1] == 0x2f && magic[2] == 0x31 && magic[3] == 0x01;
}

Image readImage(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw runtimeError(fmt::format("cannot read {}: no such file", path.string()));
  if (isExrFile(path)) return readExr(path);
  Image image;
  std::string error = plugin().read(path.string(), image);
  if (!error.empty()) throw runtimeError(fmt::format("cannot read {}: {}", path.string(), error));
  return image;
}

ImageFileInfo inspectImage(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw runtimeError(fmt::format("cannot read {}: no such file", path.string()));
  ImageFileInfo info;
  std::string error = plugin().inspect(path.string(), info);
  if (!error.empty()) throw runtimeError(fmt::format("cannot read {}: {}", path.string(), error));
  return info;
}

void writeImage(const fs::path& path, const Image& image, const ImageWriteOptions& options) {
  if (lowerExtension(path) == ".exr") {
    ExrOptions exr;
    exr.half = options.bits <= 16;
    exr.compression = options.compression;
    exr.zip_level = options.level;
    writeExr(path, image, exr);
    return;
  }
  std::vector<unsigned char> bytes;
  std::string error = plugin().encode(path.string(), image, options.bits, options.level, bytes);
  if (!error.empty()) throw runtimeError(fmt::format("cannot write {}: {}", path.string(), error));
  AtomicFile file(path);
  writeFile(file.tempPath(), std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  file.commit();
}

}  // namespace dusk::io
