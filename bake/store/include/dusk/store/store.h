// The content-addressed asset store.
//
// Layout: <cache>/<generator>/<key>.<ext> for every file an asset has, plus <key>.json, its
// manifest: the recipe, the key, the dusk version, each file's size and xxh3-128 content hash, and
// the bake time. A lookup hits only when the manifest is readable, matches the recipe, and every
// file exists with the recorded size and hash; otherwise the asset is rebaked, with a warning that
// names the bad file. Files are written atomically and the manifest last, under a per-key lock
// (flock on the hidden <key>.lock), so concurrent dusk processes never see or leave half an asset.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dusk/artifact_sink.h"
#include "dusk/store/recipe.h"

namespace dusk::store {

struct StoredFile {
  std::string extension;
  std::filesystem::path path;
  uint64_t bytes = 0;
  std::string hash;  // xxh3-128 hex
};

struct StoreEntry {
  Recipe recipe;
  std::string key;
  std::vector<StoredFile> files;
  bool cached = false;        // true when found in the store, false when baked now
  double bake_seconds = 0.0;  // of this call: lookup time when cached, generation time when baked
  std::string baked_at;       // UTC, ISO 8601, from the manifest
  uint64_t totalBytes() const;
};

// $DUSK_CACHE, else $XDG_CACHE_HOME/dusk, else $HOME/.cache/dusk.
std::filesystem::path defaultCacheDir();

class AssetStore {
 public:
  explicit AssetStore(std::filesystem::path root);
  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path filePath(const Recipe& recipe, std::string_view extension) const;
  std::filesystem::path manifestPath(const Recipe& recipe) const;

  // The valid entry for this recipe whose files are `outputs` (extensions, in order), or nullopt
  // (with a warning naming any bad file or a file list that is not `outputs`).
  std::optional<StoreEntry> lookup(const Recipe& recipe, const std::vector<std::string>& outputs) const;
  // The entry for this recipe: looked up, or, when missing, invalid or forced, made by `produce`,
  // which must write exactly the files `outputs` lists (by extension, in order) into the sink.
  StoreEntry fetch(const Recipe& recipe, const std::vector<std::string>& outputs, const std::function<void(ArtifactSink&)>& produce,
                   bool force) const;

 private:
  std::filesystem::path root_;
};

}  // namespace dusk::store
