#include "tools/experiments/selfcheck.h"

#include <cmath>
#include <exception>
#include <filesystem>
#include <functional>

#include "models/map_prior.h"
#include "sim/core/config_node.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/scene/embree/embree_scene.h"
#include "sim/scene/io/floor_plan_io.h"
#include "sim/scene/mesh/extrude.h"
#include "tools/config/config_paths.h"
#include "tools/config/construction_config.h"

namespace millimap::experiments {
namespace {

struct Check {
  std::string name;
  std::function<std::string()> run;  // returns "" on success, else what went wrong
};

std::string CheckBundledConfigs() {
  const std::string dir = config::DataDir() + "/configs";
  if (!std::filesystem::is_directory(dir)) return "no configs folder at " + dir;
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ConfigNode::LoadFile(entry.path().string());  // throws InputError naming the file
    ++count;
  }
  return count > 0 ? "" : "no YAML files in " + dir;
}

std::string CheckEmbreeOnBundledScene() {
  // scenes/corridor.yaml: the corridor's centre line is y = 1 m and its west end wall (the outer
  // shell, 0.3 m thick, centred on x = 0) has its inner face at x = 0.15 m. A ray from
  // (5, 1, 1.2) toward -x therefore hits at exactly 4.85 m.
  const ConstructionLibrary library = config::LoadBundledConstructionLibrary();
  const FloorPlan plan = LoadValidFloorPlan(config::DataDir() + "/scenes/corridor.yaml", library);
  const auto scene = EmbreeScene::Create(ExtrudeFloorPlan(plan, library));
  Ray ray;
  ray.origin = Eigen::Vector3f(5, 1, 1.2f);
  ray.direction = Eigen::Vector3f(-1, 0, 0);
  const RayHit hit = scene->Intersect(ray);
  if (!hit.hit) return "the ray missed the corridor's end wall";
  if (std::abs(hit.distance - 4.85f) > 1e-4f) {
    return "hit at " + std::to_string(hit.distance) + " m, expected 4.85 m";
  }
  if (scene->mesh().construction_names[hit.construction] != "concrete_block_plaster") {
    return "hit construction " + scene->mesh().construction_names[hit.construction];
  }
  return "";
}

std::string CheckPngRoundTrip() {
  cv::Mat image(8, 8, CV_8UC1, cv::Scalar(205));
  image.at<uint8_t>(3, 4) = 0;
  const cv::Mat back = DecodePng(EncodePng(image), "selfcheck");
  if (back.size() != image.size() || back.type() != image.type() ||
      cv::countNonZero(back != image) != 0) {
    return "PNG round trip changed pixels";
  }
  return "";
}

std::string CheckTorchMapPrior() {
  // A horizontal line against a blank map: the horizontal detector [[-1,-1,-1],[2,2,2],...]
  // responds 2 per pixel on the line and -1 on its two neighbouring rows, so the distance is
  // positive; a map against itself is exactly 0.
  cv::Mat blank(16, 16, CV_32FC1, cv::Scalar(0));
  cv::Mat line = blank.clone();
  line.row(8).setTo(1);
  if (models::MapPriorDistance(line, line) != 0.0) return "distance of a map to itself is not 0";
  if (!(models::MapPriorDistance(line, blank) > 0.0)) return "a line gives no response";
  return "";
}

}  // namespace

std::vector<SelfcheckResult> RunSelfchecks(
    const std::function<void(const SelfcheckResult&)>& each) {
  const std::vector<Check> checks = {
      {"bundled configs parse", CheckBundledConfigs},
      {"libpng round trip", CheckPngRoundTrip},
      {"Embree ray on scenes/corridor.yaml", CheckEmbreeOnBundledScene},
      {"libtorch " + models::TorchVersion() + " map-prior loss", CheckTorchMapPrior},
  };
  std::vector<SelfcheckResult> results;
  for (const Check& check : checks) {
    SelfcheckResult result{check.name, ""};
    try {
      result.problem = check.run();
    } catch (const std::exception& e) {
      result.problem = e.what();
    }
    if (each) each(result);
    results.push_back(result);
  }
  return results;
}

}  // namespace millimap::experiments
