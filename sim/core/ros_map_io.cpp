#include "sim/core/ros_map_io.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "sim/core/atomic_file.h"
#include "sim/core/config_node.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/core/number_text.h"

namespace millimap {
namespace fs = std::filesystem;

namespace {

// map_server reads negate as an integer (0 or 1); accept true/false too.
bool ReadNegate(const ConfigNode& node) {
  int v = -1;
  try {
    v = node.As<int>();
  } catch (const InputError&) {
    return node.As<bool>();
  }
  if (v != 0 && v != 1) node.Fail("expected 0 or 1, got " + std::to_string(v));
  return v == 1;
}

}  // namespace

RosMap LoadRosMap(const std::string& yaml_path) {
  const ConfigNode root = ConfigNode::LoadFile(yaml_path);
  root.RequireMap();
  RosMap map;
  const std::string image = root.Require<std::string>("image");
  map.resolution = root.Require<double>("resolution");
  if (!(map.resolution > 0)) root["resolution"].Fail("must be > 0 m per pixel");
  root.RequireKey("origin");
  const std::vector<double> origin = root["origin"].As<std::vector<double>>();
  if (origin.size() != 3)
    root["origin"].Fail("expected [x, y, yaw], got " + std::to_string(origin.size()) + " numbers");
  map.origin = {origin[0], origin[1], origin[2]};
  map.thresholds.occupied_thresh = root.Require<double>("occupied_thresh");
  map.thresholds.free_thresh = root.Require<double>("free_thresh");
  if (!(map.thresholds.free_thresh >= 0 &&
        map.thresholds.free_thresh <= map.thresholds.occupied_thresh &&
        map.thresholds.occupied_thresh <= 1)) {
    root["free_thresh"].Fail("expected 0 <= free_thresh <= occupied_thresh <= 1");
  }
  root.RequireKey("negate");
  map.thresholds.negate = ReadNegate(root["negate"]);
  map.mode = root.Get<std::string>("mode", "trinary");
  if (map.mode != "trinary" && map.mode != "scale" && map.mode != "raw") {
    root["mode"].Fail("expected trinary, scale or raw, got '" + map.mode + "'");
  }
  fs::path image_path(image);
  if (image_path.is_relative()) image_path = fs::path(yaml_path).parent_path() / image_path;
  const std::string where = root["image"].Where();
  if (!fs::exists(image_path))
    ThrowInputError(where, "image '" + image_path.string() + "' does not exist");
  const cv::Mat raw = ReadImage(image_path.string());  // grey, or colour with alpha dropped
  if (raw.channels() == 1) {
    map.image = raw;
  } else {
    // map_server: the mean of the colour channels (alpha is not a colour).
    std::vector<cv::Mat> planes;
    cv::split(raw, planes);
    cv::Mat sum = cv::Mat::zeros(raw.size(), CV_32S);
    for (const cv::Mat& plane : planes) {
      cv::Mat p;
      plane.convertTo(p, CV_32S);
      sum += p;
    }
    sum.convertTo(map.image, CV_8U, 1.0 / static_cast<double>(planes.size()));
  }
  return map;
}

void SaveRosMap(const std::string& yaml_path, const RosMap& map,
                const std::string& image_extension) {
  RequireInput(image_extension == "pgm" || image_extension == "png", yaml_path,
               "image format must be pgm or png, got '" + image_extension + "'");
  RequireInput(!map.image.empty() && map.image.type() == CV_8UC1, yaml_path,
               "expected a non-empty 8-bit single-channel map image");
  const fs::path yaml(yaml_path);
  const std::string image_name = yaml.stem().string() + "." + image_extension;
  const std::string image_path = (yaml.parent_path() / image_name).string();
  WriteImage(image_path, map.image);
  std::ostringstream s;
  s << "image: " << image_name << "\n"
    << "resolution: " << FormatNumber(map.resolution) << "\n"
    << "origin: [" << FormatNumber(map.origin.x()) << ", " << FormatNumber(map.origin.y()) << ", "
    << FormatNumber(map.origin.z()) << "]\n"
    << "negate: " << (map.thresholds.negate ? 1 : 0) << "\n"
    << "occupied_thresh: " << FormatNumber(map.thresholds.occupied_thresh) << "\n"
    << "free_thresh: " << FormatNumber(map.thresholds.free_thresh) << "\n"
    << "mode: " << map.mode << "\n";
  WriteFileAtomic(yaml_path, s.str());
}

RosMap LikeMapSaver(const RosMap& map) {
  RosMap out = map;
  out.thresholds = MapThresholds{};
  out.mode = "trinary";
  out.image = cv::Mat(map.image.size(), CV_8U);
  for (int r = 0; r < map.height(); ++r) {
    for (int c = 0; c < map.width(); ++c) out.image.at<uint8_t>(r, c) = PixelFor(map.Cell(c, r));
  }
  return out;
}

}  // namespace millimap
