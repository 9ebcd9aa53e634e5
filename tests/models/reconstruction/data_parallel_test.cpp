// Data-parallel training over c10d Gloo: two processes of one thread, each with half of every
// batch, end with the parameters of one process that trains on the whole batch. The two
// processes are this test program started again (posix_spawn) on its disabled worker test.

#include <gtest/gtest.h>

#include <netinet/in.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "models/reconstruction/checkpoint.h"
#include "models/reconstruction/generator.h"
#include "models/reconstruction/training.h"
#include "tests/support/test_folder.h"
#include "tiny_dataset.h"

extern char** environ;

namespace millimap::models {
namespace {

TrainOptions ParallelOptions() {
  TrainOptions o;
  o.generator.ngf = 4;
  o.generator.blocks = 1;
  o.discriminator.ndf = 4;
  o.loss.perceptual = 0;
  o.batch = 4;
  o.max_steps = 3;
  o.threads = 1;
  o.validation_patches = 2;
  return o;
}

ModelSidecar Train(const std::string& data, const std::string& out, int world, int rank, int port) {
  TrainRun run;
  run.dataset_dir = data;
  run.out_dir = out;
  run.distributed.world_size = world;
  run.distributed.rank = rank;
  run.distributed.master_port = port;
  run.distributed.timeout_s = 120;
  return TrainReconstruction(ParallelOptions(), run);
}

// A TCP port free right now on the loopback interface.
int FreePort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
  socklen_t length = sizeof address;
  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
  close(fd);
  return ntohs(address.sin_port);
}

// Run only as a child of the test below, which sets the environment.
TEST(DataParallel, DISABLED_WorkerProcess) {
  const char* data = std::getenv("MILLIMAP_DP_DATA");
  ASSERT_NE(data, nullptr);
  Train(data, std::getenv("MILLIMAP_DP_OUT"), 2, std::atoi(std::getenv("MILLIMAP_DP_RANK")),
        std::atoi(std::getenv("MILLIMAP_DP_PORT")));
}

pid_t StartWorker(const std::string& data, const std::string& out, int rank, int port) {
  std::vector<std::string> env_text = {
      "MILLIMAP_DP_DATA=" + data, "MILLIMAP_DP_OUT=" + out,
      "MILLIMAP_DP_RANK=" + std::to_string(rank), "MILLIMAP_DP_PORT=" + std::to_string(port),
      "OMP_NUM_THREADS=1"};
  std::vector<char*> env;
  for (std::string& e : env_text) env.push_back(e.data());
  for (char** e = environ; *e != nullptr; ++e) env.push_back(*e);
  env.push_back(nullptr);
  std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  std::string filter = "--gtest_filter=DataParallel.DISABLED_WorkerProcess";
  std::string disabled = "--gtest_also_run_disabled_tests";
  char* argv[] = {self.data(), filter.data(), disabled.data(), nullptr};
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, self.c_str(), nullptr, nullptr, argv, env.data()), 0);
  return pid;
}

TEST(DataParallel, TwoGlooProcessesMatchOneWithTheSameGlobalBatch) {
  const std::string dir = ::millimap::testing::TestFolder();
  tiny::WriteTinyDataset(dir + "/ds");
  const int port = FreePort();
  const pid_t rank0 = StartWorker(dir + "/ds", dir + "/two", 0, port);
  const pid_t rank1 = StartWorker(dir + "/ds", dir + "/two_rank1", 1, port);
  for (const pid_t pid : {rank0, rank1}) {
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "worker failed";
  }
  const ModelSidecar one = Train(dir + "/ds", dir + "/one", 1, 0, port);
  EXPECT_EQ(one.progress.step, 3);
  const auto a = MakeGenerator(ParallelOptions().generator);
  const auto b = MakeGenerator(ParallelOptions().generator);
  LoadModule(*a, dir + "/two/" + kGeneratorFile, "generator");
  LoadModule(*b, dir + "/one/" + kGeneratorFile, "generator");
  // Rank 1 writes nothing: only rank 0 checkpoints.
  EXPECT_FALSE(std::filesystem::exists(dir + "/two_rank1/" + kGeneratorFile));
  const auto p = a->named_parameters(), q = b->named_parameters();
  ASSERT_EQ(p.size(), q.size());
  torch::manual_seed(ParallelOptions().seed);  // the trainers' initial generator
  const auto initial = MakeGenerator(ParallelOptions().generator);
  bool moved = false;
  for (size_t i = 0; i < p.size(); ++i) {
    const double scale = q[i].value().abs().max().item<double>();
    const double difference = (p[i].value() - q[i].value()).abs().max().item<double>();
    EXPECT_LE(difference, 1e-5 * scale) << p[i].key();
    moved = moved || !torch::equal(q[i].value(), initial->parameters()[i]);
  }
  EXPECT_TRUE(moved) << "three steps changed no parameter";
}

}  // namespace
}  // namespace millimap::models
