#include "dusk/atomic_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <pthread.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "dusk/error.h"

namespace dusk {
namespace fs = std::filesystem;
namespace {

std::atomic<unsigned> g_counter{0};

// The temp files this process has open, for the interrupt handler.
std::mutex g_live_mutex;
std::set<std::string>& liveTemps() {
  static std::set<std::string> live;
  return live;
}

std::string cause(int err) { return std::strerror(err); }

void fsyncOrThrow(const fs::path& path, const fs::path& named, bool directory) {
  int fd = ::open(path.c_str(), (directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) throw runtimeError(fmt::format("cannot open {} to sync it: {}", named.string(), cause(errno)));
  int rc = ::fsync(fd);
  int err = errno;
  if (::close(fd) != 0 && rc == 0) {
    rc = -1;
    err = errno;
  }
  if (rc != 0) throw runtimeError(fmt::format("cannot write {}: {}", named.string(), cause(err)));
}

// Writes all of bytes to fd; false with errno set on failure.
bool writeAll(int fd, const char* data, size_t size) {
  while (size > 0) {
    ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

bool sameFile(int fd, const fs::path& path) {
  struct stat a {}, b {};
  return ::fstat(fd, &a) == 0 && ::stat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

}  // namespace

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  fs::path dir = target_.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw runtimeError(fmt::format("cannot create directory {}: {}", dir.string(), ec.message()));
  sweepStaleTemps(dir);
  for (;;) {
    // Keep the extension last so that format-by-extension writers (OIIO) still recognise the file.
    temp_ = dir / fmt::format(".{}.tmp-{}-{}{}", target_.filename().string(), ::getpid(), g_counter++,
                              target_.extension().string());
    lock_fd_ = ::open(temp_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (lock_fd_ < 0) {
      if (errno == EEXIST) continue;
      throw runtimeError(fmt::format("cannot write {}: {}", target_.string(), cause(errno)));
    }
    while (::flock(lock_fd_, LOCK_EX) != 0 && errno == EINTR) {
    }
    // A sweep in another process may have taken the file between open and flock: start again.
    if (sameFile(lock_fd_, temp_)) break;
    ::close(lock_fd_);
  }
  std::lock_guard<std::mutex> lock(g_live_mutex);
  liveTemps().insert(temp_.string());
}

AtomicFile::~AtomicFile() {
  {
    std::lock_guard<std::mutex> lock(g_live_mutex);
    liveTemps().erase(temp_.string());
  }
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void AtomicFile::commit() {
  fsyncOrThrow(temp_, target_, false);
  if (::rename(temp_.c_str(), target_.c_str()) != 0) {
    throw runtimeError(fmt::format("cannot rename {} to {}: {}", temp_.string(), target_.string(), cause(errno)));
  }
  committed_ = true;
  {
    std::lock_guard<std::mutex> lock(g_live_mutex);
    liveTemps().erase(temp_.string());
  }
  fs::path dir = target_.parent_path();
  fsyncOrThrow(dir.empty() ? fs::path(".") : dir, target_, true);
}

void writeFile(const fs::path& path, std::string_view bytes) {
  int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw runtimeError(fmt::format("cannot write {}: {}", atomicTarget(path).string(), cause(errno)));
  bool ok = writeAll(fd, bytes.data(), bytes.size());
  int err = errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (!ok) throw runtimeError(fmt::format("cannot write {}: {}", atomicTarget(path).string(), cause(err)));
}

void copyFile(const fs::path& from, const fs::path& to) {
  int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) throw runtimeError(fmt::format("cannot read {}: {}", from.string(), cause(errno)));
  int out = ::open(to.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0) {
    int err = errno;
    ::close(in);
    throw runtimeError(fmt::format("cannot write {}: {}", atomicTarget(to).string(), cause(err)));
  }
  std::vector<char> buffer(1 << 20);
  std::string failure;
  for (;;) {
    ssize_t n = ::read(in, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      failure = fmt::format("cannot read {}: {}", from.string(), cause(errno));
      break;
    }
    if (n == 0) break;
    if (!writeAll(out, buffer.data(), static_cast<size_t>(n))) {
      failure = fmt::format("cannot write {}: {}", atomicTarget(to).string(), cause(errno));
      break;
    }
  }
  ::close(in);
  if (::close(out) != 0 && failure.empty()) failure = fmt::format("cannot write {}: {}", atomicTarget(to).string(), cause(errno));
  if (!failure.empty()) throw runtimeError(failure);
}

void writeFileAtomic(const fs::path& path, std::string_view bytes) {
  AtomicFile file(path);
  writeFile(file.tempPath(), bytes);
  file.commit();
}

std::string readFile(const fs::path& path) {
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw runtimeError(fmt::format("cannot read {}: {}", path.string(), cause(errno)));
  std::string out;
  char buffer[1 << 16];
  for (;;) {
    ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      int err = errno;
      ::close(fd);
      throw runtimeError(fmt::format("cannot read {}: {}", path.string(), cause(err)));
    }
    if (n == 0) break;
    out.append(buffer, static_cast<size_t>(n));
  }
  ::close(fd);
  return out;
}

std::optional<std::string> atomicTempTarget(std::string_view filename) {
  if (filename.size() < 2 || filename[0] != '.') return std::nullopt;
  size_t tmp = filename.rfind(".tmp-");
  if (tmp == std::string_view::npos || tmp < 2) return std::nullopt;
  // .tmp-PID-N then the target's extension
  size_t i = tmp + 5;
  auto digits = [&] {
    size_t start = i;
    while (i < filename.size() && filename[i] >= '0' && filename[i] <= '9') ++i;
    return i > start;
  };
  if (!digits() || i >= filename.size() || filename[i] != '-') return std::nullopt;
  ++i;
  if (!digits()) return std::nullopt;
  std::string target(filename.substr(1, tmp - 1));
  if (filename.substr(i) != fs::path(target).extension().string()) return std::nullopt;
  return target;
}

bool isAtomicTempName(std::string_view filename) { return atomicTempTarget(filename).has_value(); }

fs::path atomicTarget(const fs::path& path) {
  std::optional<std::string> target = atomicTempTarget(path.filename().string());
  return target ? path.parent_path() / *target : path;
}

std::string nameTargetIn(std::string message, const fs::path& temp) {
  const std::string from = temp.string();
  const std::string to = atomicTarget(temp).string();
  if (from == to || from.empty()) return message;
  for (size_t at = message.find(from); at != std::string::npos; at = message.find(from, at + to.size())) {
    message.replace(at, from.size(), to);
  }
  return message;
}

int sweepStaleTemps(const fs::path& dir) {
  static std::mutex mutex;
  static std::set<std::string> swept;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!swept.insert(fs::absolute(dir).lexically_normal().string()).second) return 0;
  }
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path path = it->path();
    if (!isAtomicTempName(path.filename().string())) continue;
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) continue;
    // A writer holds its temp's lock until it commits or dies; a lock we can take is a dead writer's.
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0 && sameFile(fd, path) && ::unlink(path.c_str()) == 0) ++removed;
    ::close(fd);
  }
  return removed;
}

void removeTempsOnInterrupt() {
  static std::once_flag once;
  std::call_once(once, [] {
    sigset_t set;
    sigemptyset(&set);
    for (int sig : {SIGINT, SIGTERM}) {
      // A signal the parent set to be ignored (a shell's background job and SIGINT) stays ignored.
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler != SIG_IGN) sigaddset(&set, sig);
    }
    // Every thread started after this inherits the mask, so only the waiter below sees the signals.
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set] {
      int sig = 0;
      while (sigwait(&set, &sig) != 0) {
      }
      int removed = 0;
      {
        std::lock_guard<std::mutex> lock(g_live_mutex);
        for (const std::string& path : liveTemps()) removed += ::unlink(path.c_str()) == 0 ? 1 : 0;
      }
      std::string line = fmt::format("{}dusk: interrupted by {} (exit {}); removed {} unfinished file{}\n",
                                     ::isatty(STDERR_FILENO) ? "\n" : "", sig == SIGINT ? "SIGINT" : "SIGTERM", 128 + sig, removed, removed == 1 ? "" : "s");
      [[maybe_unused]] ssize_t n = ::write(STDERR_FILENO, line.data(), line.size());
      ::_exit(128 + sig);
    }).detach();
  });
}

}  // namespace dusk
