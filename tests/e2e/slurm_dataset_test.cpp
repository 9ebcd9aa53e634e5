// Sharded dataset generation on a real (one-node) Slurm cluster, as the README shows it:
// tools/slurm-local.sh starts slurmctld, slurmd and munged on 127.0.0.1; an `sbatch --array`
// of `millimap dataset --shard k/4` jobs writes one folder; `dataset --merge` joins the
// manifests; the folder equals an unsharded run's byte for byte; the cluster is stopped.
// Needs root and Debian's slurm-wlm and munge (tools/install-deps.sh installs them).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <utility>

#include "tests/e2e/cli_runner.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

int Shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Stops the cluster however the test ends.
class LocalSlurm {
 public:
  // In a short folder of its own: slurmd's sockets live there, and a Unix socket's path may
  // have at most 107 characters.
  LocalSlurm() {
    char name[] = "/tmp/mmslurm.XXXXXX";
    if (::mkdtemp(name) == nullptr) return;
    dir_ = name;
    started_ = Shell(Script() + " start " + dir_ + " > /dev/null") == 0;
  }
  LocalSlurm(const LocalSlurm&) = delete;
  LocalSlurm& operator=(const LocalSlurm&) = delete;
  ~LocalSlurm() {
    if (!dir_.empty()) Shell(Script() + " stop " + dir_);
  }
  const std::string& dir() const { return dir_; }
  bool started() const { return started_; }
  std::string Env() const { return "SLURM_CONF=" + dir_ + "/slurm.conf "; }

 private:
  static std::string Script() { return std::string(MILLIMAP_SOURCE_DIR) + "/tools/slurm-local.sh"; }
  std::string dir_;
  bool started_ = false;
};

TEST(SlurmDataset, SlowShardedJobArrayOnALocalClusterEqualsUnsharded) {
  if (::geteuid() != 0) GTEST_SKIP() << "slurmd needs root";
  const std::string dir = testing::TestFolder();
  const std::string run = dir + "/runs/three_rooms";
  const testing::CliResult sim = testing::RunMillimap(
      "-q simulate --scene " MILLIMAP_SOURCE_DIR "/scenes/three_rooms.yaml --duration 8 "
      "--seed 5 --threads 1 --out " + run);
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const std::string whole = dir + "/whole", ds = dir + "/ds";
  ASSERT_EQ(testing::RunMillimap("-q dataset --runs " + dir + "/runs/* --out " + whole).exit_code,
            0);

  const LocalSlurm cluster;
  ASSERT_TRUE(cluster.started()) << "tools/slurm-local.sh start failed; logs in "
                                 << cluster.dir() << "/log";
  // The README's example, with 4 tasks; --wait returns when the whole array has finished.
  const std::string job = "cd " + dir + " && " + cluster.Env() +
                          "timeout 600 sbatch --quiet --wait --array=1-4 --output=" + dir +
                          "/slurm-%A_%a.out --wrap '" MILLIMAP_BINARY " -q dataset --runs " +
                          dir + "/runs/* --out " + ds + " --shard ${SLURM_ARRAY_TASK_ID}/4'";
  ASSERT_EQ(Shell(job), 0) << job;
  ASSERT_EQ(testing::RunMillimap("-q dataset --merge " + ds).exit_code, 0);
  EXPECT_EQ(Shell("diff -r " + whole + " " + ds), 0);
  // The array had four tasks, each with its log.
  EXPECT_EQ(Shell("test $(ls " + dir + "/slurm-*_*.out | wc -l) -eq 4"), 0);
}

}  // namespace
}  // namespace millimap
