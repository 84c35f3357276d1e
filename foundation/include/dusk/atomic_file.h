// Atomic file writes: write a hidden temp file in the target's directory, fsync it, rename it over
// the target, fsync the directory. Readers see either the old file or the complete new one, never
// a partial one, even when the writer is killed.
//
// Temp files are `.<name>.tmp-<pid>-<n><ext>`; the writer holds an flock on its temp until it
// commits or goes. A writer killed with SIGKILL (or a crash, or a lost machine) leaves its temp
// behind, unlocked: the next dusk that writes into that folder removes it (sweepStaleTemps). The
// lock, not the PID, tells a dead writer from a live one, so the rule holds for writers on other
// machines too wherever flock works across them (local file systems; NFS since Linux 2.6.12, where
// flock is emulated with byte-range locks; CephFS; Lustre mounted with -o flock). On SIGINT and
// SIGTERM dusk removes its own temps and exits 130 or 143 (removeTempsOnInterrupt).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace dusk {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // removes the temp file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Where to write the content (by any means that opens the path and truncates it: stdio, OIIO,
  // OpenEXR, writeFile). Exists, empty, locked by this object.
  const std::filesystem::path& tempPath() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  // fsync temp, rename onto target, fsync directory. Throws a runtime Error on failure.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool committed_ = false;
  int lock_fd_ = -1;
};

// Writes bytes to path directly (not atomically; for temp paths handed out by AtomicFile or a sink).
// Every write and the close are checked; an error names the target (see atomicTarget) and the
// cause ("No space left on device").
void writeFile(const std::filesystem::path& path, std::string_view bytes);
// Copies a file to path (a temp path, like writeFile), every read and write checked.
void copyFile(const std::filesystem::path& from, const std::filesystem::path& to);
// Writes bytes to path atomically (creating parent directories).
void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes);
// Reads a whole file; throws a runtime Error naming it on failure.
std::string readFile(const std::filesystem::path& path);
// True for the hidden temp names AtomicFile uses.
bool isAtomicTempName(std::string_view filename);
// The target's file name of a temp name (".a.png.tmp-12-0.png" -> "a.png"), nullopt for other names.
std::optional<std::string> atomicTempTarget(std::string_view filename);
// The file a temp path will become (`dir/.NAME.tmp-PID-N.ext` -> `dir/NAME`); other paths as given.
// Messages name this, never the hidden temp.
std::filesystem::path atomicTarget(const std::filesystem::path& path);
// message with every occurrence of the temp path replaced by its target.
std::string nameTargetIn(std::string message, const std::filesystem::path& temp);

// Removes the temps in dir whose writer is gone (their lock can be taken); each folder once per
// process (AtomicFile calls it for the folder it writes into). Returns how many it removed.
int sweepStaleTemps(const std::filesystem::path& dir);

// From now on SIGINT and SIGTERM remove this process's temp files, say so on stderr and exit with
// 128 + the signal (130, 143). Call before starting any thread: it blocks the two signals in the
// caller, and a thread waits for them.
void removeTempsOnInterrupt();

}  // namespace dusk
