// Atomic file writes: write a hidden temp file in the target's directory, fsync it, rename it over
// the target, fsync the directory. Readers see either the old file or the complete new one, never
// a partial one, even when the writer is killed; a killed writer leaves only a hidden
// `.<name>.tmp-<pid>-<n><ext>` file behind.
#pragma once

#include <filesystem>
#include <string_view>

namespace dusk {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // removes the temp file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Where to write the content (by any means: stdio, OIIO, ...). Does not exist yet.
  const std::filesystem::path& tempPath() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  // fsync temp, rename onto target, fsync directory. Throws a runtime Error on failure.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

// Writes bytes to path directly (not atomically; for temp paths handed out by AtomicFile or a sink).
void writeFile(const std::filesystem::path& path, std::string_view bytes);
// Writes bytes to path atomically (creating parent directories).
void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes);
// Reads a whole file; throws a runtime Error naming it on failure.
std::string readFile(const std::filesystem::path& path);
// True for the hidden temp names AtomicFile uses.
bool isAtomicTempName(std::string_view filename);

}  // namespace dusk
