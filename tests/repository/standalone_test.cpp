// The repository stands alone: a user's clone has nothing beside it, so no file in it may read
// the developers' reference shelf one folder up, or cite its notes instead of a primary source.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace millimap {
namespace {

namespace fs = std::filesystem;

// Every file of the source tree, minus version control and the ignored top-level build outputs.
std::vector<fs::path> SourceFiles() {
  const fs::path root = MILLIMAP_SOURCE_DIR;
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string name = it->path().filename().string();
    const bool ignored_top =
        it.depth() == 0 && (name.rfind("build", 0) == 0 || name == "out" || name == ".cache");
    if (it->is_directory() && (name == ".git" || ignored_top)) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file()) files.push_back(it->path());
  }
  return files;
}

std::string Contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Repository, NoFileReadsTheReferenceShelfOrCitesItsNotes) {
  // Spelled in pieces so that this file does not match itself.
  const std::vector<std::string> needles = {std::string("../") + "shared",
                                            std::string("FACTS") + ".md"};
  const std::vector<fs::path> files = SourceFiles();
  ASSERT_GT(files.size(), 100u) << "the walk found too few files under " << MILLIMAP_SOURCE_DIR;
  for (const fs::path& file : files) {
    const std::string text = Contents(file);
    for (const std::string& needle : needles) {
      EXPECT_EQ(text.find(needle), std::string::npos) << file << " names " << needle;
    }
  }
}

TEST(Repository, ShipsTheRealFloorPlansWithTheirSources) {
  const fs::path maps = fs::path(MILLIMAP_SOURCE_DIR) / "scenes" / "maps";
  for (const char* name : {"willow-full.yaml", "willow-full.pgm", "small_house.yaml",
                           "small_house.pgm", "SOURCES.md"}) {
    EXPECT_TRUE(fs::is_regular_file(maps / name)) << maps / name;
  }
  const std::string sources = Contents(maps / "SOURCES.md");
  EXPECT_NE(sources.find("stage_ros"), std::string::npos);
  EXPECT_NE(sources.find("aws-robomaker-small-house-world"), std::string::npos);
}

// The project headers a file of `folder` may include: its own layer and the ones below it.
struct Layer {
  std::string folder;
  std::vector<std::string> may_include;
};

TEST(Repository, LowerLayersNeverIncludeHigherOnesAndOnlyModelsSeesTorch) {
  const std::vector<Layer> layers = {
      {"sim/core/", {"sim/core/"}},
      {"sim/recording/", {"sim/core/", "sim/recording/"}},
      {"sim/", {"sim/"}},
      {"mapping/", {"sim/core/", "sim/recording/", "mapping/"}},
      {"models/features/", {"sim/core/", "sim/recording/", "models/features/"}},
      {"models/", {"sim/core/", "sim/recording/", "mapping/", "models/"}},
  };
  const fs::path root = MILLIMAP_SOURCE_DIR;
  for (const fs::path& file : SourceFiles()) {
    const std::string ext = file.extension().string();
    if (ext != ".h" && ext != ".cpp") continue;
    const std::string rel = fs::relative(file, root).string();
    const Layer* layer = nullptr;
    for (const Layer& l : layers) {
      if (rel.rfind(l.folder, 0) == 0) {
        layer = &l;
        break;
      }
    }
    std::istringstream lines(Contents(file));
    std::string line;
    while (std::getline(lines, line)) {
      if (line.rfind("#include", 0) != 0) continue;
      const bool torch = line.find("<torch/") != std::string::npos ||
                         line.find("<ATen/") != std::string::npos ||
                         line.find("<c10/") != std::string::npos;
      const bool in_models = rel.rfind("models/", 0) == 0 && rel.rfind("models/features/", 0) != 0;
      EXPECT_TRUE(!torch || in_models || rel.rfind("tests/models/", 0) == 0)
          << rel << " includes torch: " << line;
      const size_t quote = line.find('"');
      if (layer == nullptr || quote == std::string::npos) continue;
      const std::string header = line.substr(quote + 1, line.find('"', quote + 1) - quote - 1);
      if (header.find('/') == std::string::npos) continue;  // generated, e.g. millimap_version.h
      bool allowed = false;
      for (const std::string& prefix : layer->may_include) {
        allowed = allowed || header.rfind(prefix, 0) == 0;
      }
      EXPECT_TRUE(allowed) << rel << " (layer " << layer->folder << ") includes " << header;
    }
  }
}

}  // namespace
}  // namespace millimap
