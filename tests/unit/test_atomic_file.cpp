// Atomic writes: a writer killed mid-write leaves no visible output and no damaged old file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <optional>

#include "dusk/atomic_file.h"
#include "dusk/error.h"
#include "test_support.h"

namespace dusk {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> visibleFiles(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::string name = e.path().filename().string();
    if (!isAtomicTempName(name)) out.push_back(name);
  }
  return out;
}

// Forks a child that starts writing `target` through AtomicFile, writes half of its data, and
// is killed by SIGKILL before it can commit.
void killedWriter(const fs::path& target, const fs::path& second = {}) {
  pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    AtomicFile file(target);
    std::optional<AtomicFile> other;
    if (!second.empty()) other.emplace(second);
    std::ofstream out(file.tempPath(), std::ios::binary);
    std::string half(1 << 20, 'x');
    out.write(half.data(), static_cast<std::streamsize>(half.size()));
    out.flush();
    ::kill(::getpid(), SIGKILL);
    ::_exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_EQ(WTERMSIG(status), SIGKILL);
}

TEST(AtomicFile, KilledWriterLeavesNoVisibleOutput) {
  test::TempDir dir;
  killedWriter(dir / "asset.exr");
  EXPECT_FALSE(fs::exists(dir / "asset.exr"));
  EXPECT_TRUE(visibleFiles(dir.path()).empty());
}

TEST(AtomicFile, KilledWriterLeavesTheOldFileIntact) {
  test::TempDir dir;
  writeFileAtomic(dir / "asset.json", "old content");
  killedWriter(dir / "asset.json");
  EXPECT_EQ(readFile(dir / "asset.json"), "old content");
  EXPECT_EQ(visibleFiles(dir.path()), std::vector<std::string>{"asset.json"});
}

TEST(AtomicFile, CommitReplacesAndUncommittedIsRemoved) {
  test::TempDir dir;
  writeFileAtomic(dir / "a.txt", "one");
  writeFileAtomic(dir / "a.txt", "two");
  EXPECT_EQ(readFile(dir / "a.txt"), "two");
  {
    AtomicFile file(dir / "b.txt");
    writeFile(file.tempPath(), "never committed");
    EXPECT_TRUE(isAtomicTempName(file.tempPath().filename().string()));
    EXPECT_EQ(file.tempPath().extension(), ".txt");  // writers that pick a format by extension still work
  }
  EXPECT_FALSE(fs::exists(dir / "b.txt"));
  std::vector<std::string> all;
  for (const auto& e : fs::directory_iterator(dir.path())) all.push_back(e.path().filename().string());
  EXPECT_EQ(all, std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, CreatesParentDirectoriesAndReportsFailures) {
  test::TempDir dir;
  writeFileAtomic(dir / "deep/er/c.txt", "x");
  EXPECT_EQ(readFile(dir / "deep/er/c.txt"), "x");
  EXPECT_THROW(readFile(dir / "missing.txt"), Error);
  std::ofstream(dir / "plain") << "file";
  EXPECT_THROW(writeFileAtomic(dir / "plain/child.txt", "x"), Error);  // parent is a file
}

// A child that opens an AtomicFile on target, signals `ready` and waits for `go` before committing.
struct LiveWriter {
  pid_t pid = -1;
  int ready[2] = {-1, -1};
  int go[2] = {-1, -1};
  explicit LiveWriter(const fs::path& target) {
    EXPECT_EQ(::pipe(ready), 0);
    EXPECT_EQ(::pipe(go), 0);
    pid = ::fork();
    if (pid == 0) {
      AtomicFile file(target);
      writeFile(file.tempPath(), "live");
      char c = 'r';
      if (::write(ready[1], &c, 1) != 1 || ::read(go[0], &c, 1) != 1) ::_exit(3);
      try {
        file.commit();
      } catch (...) {
        ::_exit(2);
      }
      ::_exit(0);
    }
    char c = 0;
    EXPECT_EQ(::read(ready[0], &c, 1), 1);
  }
  int finish() {
    char c = 'g';
    EXPECT_EQ(::write(go[1], &c, 1), 1);
    int status = 0;
    ::waitpid(pid, &status, 0);
    for (int fd : {ready[0], ready[1], go[0], go[1]}) ::close(fd);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

std::vector<std::string> tempFiles(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (isAtomicTempName(e.path().filename().string())) out.push_back(e.path().filename().string());
  }
  return out;
}

TEST(AtomicFile, KilledWritersTempsAreSweptLiveWritersAreNot) {
  test::TempDir dir;
  killedWriter(dir / "dead.exr", dir / "dead.json");
  ASSERT_EQ(tempFiles(dir.path()).size(), 2u);  // what kill -9 leaves
  EXPECT_EQ(sweepStaleTemps(dir.path()), 2);
  EXPECT_TRUE(tempFiles(dir.path()).empty());
  EXPECT_EQ(sweepStaleTemps(dir.path()), 0);  // once per folder and process

  test::TempDir other;
  LiveWriter live(other / "live.txt");  // another process, still writing
  ASSERT_EQ(tempFiles(other.path()).size(), 1u);
  EXPECT_EQ(sweepStaleTemps(other.path()), 0);  // its temp is locked: kept
  EXPECT_EQ(tempFiles(other.path()).size(), 1u);
  EXPECT_EQ(live.finish(), 0);  // and it commits
  EXPECT_EQ(readFile(other / "live.txt"), "live");
  EXPECT_TRUE(tempFiles(other.path()).empty());
}

TEST(AtomicFile, AWriterSweepsTheFolderItWritesInto) {
  test::TempDir dir;
  killedWriter(dir / "a.png");
  std::ofstream(dir / ".not.a.temp") << "kept";  // hidden, but not a temp name
  writeFileAtomic(dir / "b.png", "b");
  EXPECT_TRUE(tempFiles(dir.path()).empty());
  EXPECT_TRUE(fs::exists(dir / ".not.a.temp"));
}

TEST(AtomicFile, TempNamesAndTheirTargets) {
  EXPECT_EQ(atomicTempTarget(".frame.0001.exr.tmp-123-4.exr"), "frame.0001.exr");
  EXPECT_EQ(atomicTempTarget(".index.json.tmp-9-0.json"), "index.json");
  EXPECT_EQ(atomicTempTarget(".noext.tmp-9-0"), "noext");
  EXPECT_FALSE(atomicTempTarget("frame.0001.exr").has_value());
  EXPECT_FALSE(atomicTempTarget(".a.exr.tmp-x-0.exr").has_value());
  EXPECT_FALSE(atomicTempTarget(".a.exr.tmp-1-0.png").has_value());  // the extension must be the target's
  EXPECT_FALSE(atomicTempTarget(".a.lock").has_value());
  EXPECT_EQ(atomicTarget("out/.f.png.tmp-1-2.png"), fs::path("out/f.png"));
  EXPECT_EQ(atomicTarget("out/f.png"), fs::path("out/f.png"));
  EXPECT_EQ(nameTargetIn("cannot open \"d/.x.exr.tmp-5-6.exr\" (d/.x.exr.tmp-5-6.exr)", "d/.x.exr.tmp-5-6.exr"),
            "cannot open \"d/x.exr\" (d/x.exr)");
}

// /dev/full fails every write with ENOSPC, as a full disk does.
TEST(AtomicFile, FailedWritesNameTheTargetAndTheCause) {
  try {
    writeFile("/dev/full", std::string(100000, 'x'));
    FAIL() << "writing /dev/full succeeded";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write /dev/full: No space left on device");
  }
  test::TempDir dir;
  writeFileAtomic(dir / "src.bin", std::string(3 << 20, 'y'));
  try {
    copyFile(dir / "src.bin", "/dev/full");
    FAIL() << "copying to /dev/full succeeded";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write /dev/full: No space left on device");
  }
  AtomicFile file(dir / "copy.bin");
  copyFile(dir / "src.bin", file.tempPath());
  file.commit();
  EXPECT_EQ(readFile(dir / "copy.bin"), std::string(3 << 20, 'y'));
  try {
    AtomicFile ro(fs::path("/proc/dusk-test/x.txt"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).find(".tmp-"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dusk
