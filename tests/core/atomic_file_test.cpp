#include "sim/core/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sim/core/error.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {
namespace fs = std::filesystem;

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class AtomicFileTest : public ::testing::Test {
 protected:
  // Not created: the writers make the folders they write into.
  void SetUp() override { dir_ = fs::path(testing::TestFolder()) / "dir"; }
  fs::path dir_;
};

TEST_F(AtomicFileTest, WritesIntoNewDirectories) {
  const fs::path target = dir_ / "a" / "b.txt";
  WriteFileAtomic(target.string(), "hello");
  EXPECT_EQ(Read(target), "hello");
  EXPECT_EQ(std::distance(fs::directory_iterator(target.parent_path()), fs::directory_iterator()),
            1);
}

TEST_F(AtomicFileTest, FailedWriterKeepsOldContentAndLeavesNoTemporary) {
  const fs::path target = dir_ / "keep.txt";
  WriteFileAtomic(target.string(), "old");
  EXPECT_THROW(WriteViaTemporary(target.string(),
                                 [](const std::string& tmp) {
                                   std::ofstream(tmp) << "half";
                                   return false;
                                 }),
               IoError);
  EXPECT_EQ(Read(target), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicFileTest, TemporaryKeepsExtension) {
  std::string seen;
  WriteViaTemporary((dir_ / "map.png").string(), [&seen](const std::string& tmp) {
    seen = tmp;
    std::ofstream(tmp) << "x";
    return true;
  });
  EXPECT_EQ(fs::path(seen).extension(), ".png");
  EXPECT_TRUE(fs::exists(dir_ / "map.png"));
}

// What writers killed mid-file leave: removed when their process is gone or a zombie not yet
// reaped (as timeout(1) leaves the one it killed), kept while it lives (another shard's).
TEST_F(AtomicFileTest, StaleTemporariesOfDeadAndZombieProcessesAreRemoved) {
  fs::create_directories(dir_);
  const pid_t zombie = fork();
  ASSERT_GE(zombie, 0);
  if (zombie == 0) _exit(0);
  // Its parent (this test) has not reaped it yet: it is a zombie until waitpid below.
  for (int i = 0; i < 200 && !fs::exists("/proc/" + std::to_string(zombie)); ++i) usleep(1000);
  usleep(50000);
  auto temporary = [&](long pid) {
    const fs::path p = dir_ / (".000001.tmp" + std::to_string(pid) + ".bin");
    std::ofstream(p) << "half";
    return p;
  };
  const fs::path dead = temporary(99999999), of_zombie = temporary(zombie),
                 live = temporary(::getpid()), whole = dir_ / "000001.bin";
  std::ofstream(whole) << "whole";
  EXPECT_EQ(RemoveStaleTemporaries(dir_.string()), 2u);
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_FALSE(fs::exists(of_zombie));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(whole));
  waitpid(zombie, nullptr, 0);
}

}  // namespace
}  // namespace millimap
