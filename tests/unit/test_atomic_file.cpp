// Atomic writes: a writer killed mid-write leaves no visible output and no damaged old file.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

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
void killedWriter(const fs::path& target) {
  pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    AtomicFile file(target);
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

}  // namespace
}  // namespace dusk
