#include "dusk/store/store.h"

#include <fcntl.h>
#include <spdlog/spdlog.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>

#include "dusk/atomic_file.h"
#include "dusk/error.h"
#include "dusk/hash.h"
#include "dusk/version.h"

namespace dusk::store {

namespace fs = std::filesystem;

uint64_t StoreEntry::totalBytes() const {
  uint64_t total = 0;
  for (const StoredFile& f : files) total += f.bytes;
  return total;
}

fs::path defaultCacheDir() {
  if (const char* dir = std::getenv("DUSK_CACHE"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "dusk";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "dusk";
  throw usageError("no cache directory: set --cache, DUSK_CACHE, XDG_CACHE_HOME or HOME");
}

namespace {

// An exclusive flock held for the lifetime of the object.
class KeyLock {
 public:
  explicit KeyLock(const fs::path& path) {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    if (ec) throw runtimeError(fmt::format("cannot create the cache directory {}: {}", path.parent_path().string(), ec.message()));
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw runtimeError(fmt::format("cannot open lock file {}: {}", path.string(), std::strerror(errno)));
    while (::flock(fd_, LOCK_EX) != 0) {
      if (errno != EINTR) {
        int err = errno;
        ::close(fd_);
        throw runtimeError(fmt::format("cannot lock {}: {}", path.string(), std::strerror(err)));
      }
    }
  }
  ~KeyLock() { ::close(fd_); }
  KeyLock(const KeyLock&) = delete;
  KeyLock& operator=(const KeyLock&) = delete;

 private:
  int fd_ = -1;
};

class StoreSink : public ArtifactSink {
 public:
  StoreSink(const AssetStore& store, const Recipe& recipe, std::vector<std::string> allowed)
      : store_(store), recipe_(recipe), allowed_(std::move(allowed)) {}

  fs::path file(std::string_view extension) override {
    std::string ext(extension);
    if (std::find(allowed_.begin(), allowed_.end(), ext) == allowed_.end()) {
      throw runtimeError(fmt::format("generator {} wrote an undeclared .{} file", recipe_.generator, ext));
    }
    auto& slot = files_[ext];
    if (!slot) slot = std::make_unique<AtomicFile>(store_.filePath(recipe_, ext));
    return slot->tempPath();
  }

  std::vector<StoredFile> commit() {
    std::vector<StoredFile> out;
    for (const std::string& ext : allowed_) {
      auto it = files_.find(ext);
      std::error_code ec;
      if (it == files_.end() || fs::file_size(it->second->tempPath(), ec) == 0 || ec) {
        throw runtimeError(fmt::format("generator {} did not write its .{} file", recipe_.generator, ext));
      }
      StoredFile f;
      f.extension = ext;
      f.path = it->second->target();
      f.bytes = fs::file_size(it->second->tempPath());
      f.hash = hashFile(it->second->tempPath()).hex();
      out.push_back(std::move(f));
    }
    for (const std::string& ext : allowed_) files_[ext]->commit();
    return out;
  }

 private:
  const AssetStore& store_;
  const Recipe& recipe_;
  std::vector<std::string> allowed_;
  std::map<std::string, std::unique_ptr<AtomicFile>> files_;
};

std::string utcNow() {
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

AssetStore::AssetStore(fs::path root) : root_(std::move(root)) {}

fs::path AssetStore::filePath(const Recipe& recipe, std::string_view extension) const {
  return root_ / recipe.generator / fmt::format("{}.{}", recipe.key(), extension);
}

fs::path AssetStore::manifestPath(const Recipe& recipe) const { return filePath(recipe, "json"); }

std::optional<StoreEntry> AssetStore::lookup(const Recipe& recipe, const std::vector<std::string>& outputs) const {
  auto start = std::chrono::steady_clock::now();
  const fs::path manifest_path = manifestPath(recipe);
  std::error_code ec;
  if (!fs::exists(manifest_path, ec)) return std::nullopt;
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(readFile(manifest_path));
  } catch (const std::exception& e) {
    spdlog::warn("cache manifest {} is unreadable or corrupt ({}); rebaking", manifest_path.string(), e.what());
    return std::nullopt;
  }
  StoreEntry entry;
  entry.recipe = recipe;
  entry.key = recipe.key();
  entry.cached = true;
  try {
    if (manifest.at("key").get<std::string>() != entry.key || manifest.at("recipe") != recipe.toJson()) {
      spdlog::warn("cache manifest {} does not match its recipe; rebaking", manifest_path.string());
      return std::nullopt;
    }
    entry.baked_at = manifest.at("baked_at").get<std::string>();
    for (const nlohmann::json& jf : manifest.at("files")) {
      StoredFile f;
      f.extension = jf.at("extension").get<std::string>();
      f.path = filePath(recipe, f.extension);
      f.bytes = jf.at("bytes").get<uint64_t>();
      f.hash = jf.at("xxh3_128").get<std::string>();
      entry.files.push_back(std::move(f));
    }
  } catch (const nlohmann::json::exception& e) {
    spdlog::warn("cache manifest {} is incomplete ({}); rebaking", manifest_path.string(), e.what());
    return std::nullopt;
  }
  // The files must be the ones the generator writes for this recipe, in its order (an edited but
  // well-formed manifest is not trusted).
  std::vector<std::string> listed;
  for (const StoredFile& f : entry.files) listed.push_back(f.extension);
  if (listed != outputs) {
    spdlog::warn("cache manifest {} lists the files {} where the generator writes {}; rebaking", manifest_path.string(),
                 fmt::format("[{}]", fmt::join(listed, ", ")), fmt::format("[{}]", fmt::join(outputs, ", ")));
    return std::nullopt;
  }
  for (const StoredFile& f : entry.files) {
    if (!fs::is_regular_file(f.path, ec)) {
      spdlog::warn("cached file {} is missing; rebaking", f.path.string());
      return std::nullopt;
    }
    if (fs::file_size(f.path, ec) != f.bytes || hashFile(f.path).hex() != f.hash) {
      spdlog::warn("cached file {} does not match its recorded content hash (truncated or edited); rebaking",
                   f.path.string());
      return std::nullopt;
    }
  }
  entry.bake_seconds = secondsSince(start);
  return entry;
}

StoreEntry AssetStore::fetch(const Recipe& recipe, const std::vector<std::string>& outputs, const std::function<void(ArtifactSink&)>& produce,
                             bool force) const {
  auto start = std::chrono::steady_clock::now();
  const std::string key = recipe.key();
  KeyLock lock(root_ / recipe.generator / fmt::format(".{}.lock", key));
  sweepStaleTemps(root_ / recipe.generator);  // what killed bakes left in this generator's folder
  if (!force) {
    if (auto hit = lookup(recipe, outputs)) {
      hit->bake_seconds = secondsSince(start);
      return *hit;
    }
  }
  StoreSink sink(*this, recipe, outputs);
  try {
    produce(sink);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw runtimeError(fmt::format("generator {} failed: {}", recipe.generator, e.what()));
  }
  StoreEntry entry;
  entry.recipe = recipe;
  entry.key = key;
  entry.cached = false;
  entry.files = sink.commit();
  entry.baked_at = utcNow();
  entry.bake_seconds = secondsSince(start);

  nlohmann::json files = nlohmann::json::array();
  for (const StoredFile& f : entry.files) {
    files.push_back({{"extension", f.extension}, {"path", f.path.filename().string()}, {"bytes", f.bytes}, {"xxh3_128", f.hash}});
  }
  nlohmann::json manifest = {{"key", key},
                             {"recipe", recipe.toJson()},
                             {"dusk_version", kVersion},
                             {"files", files},
                             {"baked_at", entry.baked_at},
                             {"bake_seconds", entry.bake_seconds}};
  writeFileAtomic(manifestPath(recipe), manifest.dump(2) + "\n");
  return entry;
}

}  // namespace dusk::store
