#include "dusk/atomic_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "dusk/error.h"

namespace dusk {
namespace {

std::atomic<unsigned> g_counter{0};

void fsyncOrThrow(const std::filesystem::path& path, bool directory) {
  int fd = ::open(path.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) throw runtimeError(fmt::format("cannot open {} to sync it: {}", path.string(), std::strerror(errno)));
  int rc = ::fsync(fd);
  int err = errno;
  ::close(fd);
  if (rc != 0) throw runtimeError(fmt::format("cannot sync {}: {}", path.string(), std::strerror(err)));
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  std::filesystem::path dir = target_.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw runtimeError(fmt::format("cannot create directory {}: {}", dir.string(), ec.message()));
  // Keep the extension last so that format-by-extension writers (OIIO) still recognise the file.
  temp_ = dir / fmt::format(".{}.tmp-{}-{}{}", target_.filename().string(), ::getpid(), g_counter++,
                            target_.extension().string());
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void AtomicFile::commit() {
  fsyncOrThrow(temp_, false);
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    throw runtimeError(fmt::format("cannot rename {} to {}: {}", temp_.string(), target_.string(), std::strerror(errno)));
  }
  committed_ = true;
  std::filesystem::path dir = target_.parent_path();
  fsyncOrThrow(dir.empty() ? std::filesystem::path(".") : dir, true);
}

void writeFile(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw runtimeError(fmt::format("cannot write {}: {}", path.string(), std::strerror(errno)));
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.flush();
  if (!out) throw runtimeError(fmt::format("cannot write {}: {}", path.string(), std::strerror(errno)));
}

void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes) {
  AtomicFile file(path);
  writeFile(file.tempPath(), bytes);
  file.commit();
}

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw runtimeError(fmt::format("cannot read {}: {}", path.string(), std::strerror(errno)));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw runtimeError(fmt::format("cannot read {}: I/O error", path.string()));
  return std::move(ss).str();
}

bool isAtomicTempName(std::string_view filename) {
  return filename.size() > 1 && filename[0] == '.' && filename.find(".tmp-") != std::string_view::npos;
}

}  // namespace dusk
