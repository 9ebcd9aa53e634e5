#include "sim/core/ros_map_io.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "sim/core/atomic_file.h"
#include "sim/core/config_node.h"
#include "sim/core/error.h"

namespace millimap {
namespace fs = std::filesystem;

namespace {

std::string Num(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, result.ptr);
}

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

// Reads the next header token of a PGM, skipping whitespace and # comments.
bool NextToken(std::istream& in, std::string* token) {
  token->clear();
  int c;
  while ((c = in.get()) != EOF) {
    if (c == '#') {
      while ((c = in.get()) != EOF && c != '\n') {
      }
      continue;
    }
    if (std::isspace(c)) {
      if (!token->empty()) return true;
      continue;
    }
    token->push_back(static_cast<char>(c));
  }
  return !token->empty();
}

}  // namespace

void CheckPgmHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) ThrowInputError(path, "cannot open image");
  std::string magic, w, h, maxval;
  if (!NextToken(in, &magic) || (magic != "P5" && magic != "P2")) {
    ThrowInputError(path, "not a PGM image: magic number '" + magic + "', expected P5 or P2");
  }
  auto number = [&](const std::string& token, const char* what) {
    int v = 0;
    const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
    if (token.empty() || r.ec != std::errc() || r.ptr != token.data() + token.size() || v <= 0) {
      ThrowInputError(path, std::string("bad PGM header: ") + what + " '" + token +
                                "', expected a positive integer");
    }
    return v;
  };
  NextToken(in, &w);
  const int width = number(w, "width");
  NextToken(in, &h);
  const int height = number(h, "height");
  NextToken(in, &maxval);
  const int max = number(maxval, "maxval");
  if (max > 255) ThrowInputError(path, "16-bit PGM (maxval " + maxval + ") is not supported; expected maxval <= 255");
  if (magic == "P5") {
    // Exactly one whitespace byte follows maxval (NextToken consumed it); then the pixels.
    const std::streamoff start = in.tellg();
    in.seekg(0, std::ios::end);
    const std::streamoff available = in.tellg() - start;
    const std::streamoff needed = static_cast<std::streamoff>(width) * height;
    if (available < needed) {
      ThrowInputError(path, "truncated PGM: header says " + w + " x " + h + " = " +
                                std::to_string(needed) + " pixels, file holds " +
                                std::to_string(available) + " bytes after the header");
    }
  }
}

RosMap LoadRosMap(const std::string& yaml_path) {
  const ConfigNode root = ConfigNode::LoadFile(yaml_path);
  root.RequireMap();
  RosMap map;
  const std::string image = root.Require<std::string>("image");
  map.resolution = root.Require<double>("resolution");
  if (!(map.resolution > 0)) root["resolution"].Fail("must be > 0 m per pixel");
  root.RequireKey("origin");
  const std::vector<double> origin = root["origin"].As<std::vector<double>>();
  if (origin.size() != 3) root["origin"].Fail("expected [x, y, yaw], got " + std::to_string(origin.size()) + " numbers");
  map.origin = {origin[0], origin[1], origin[2]};
  map.thresholds.occupied_thresh = root.Require<double>("occupied_thresh");
  map.thresholds.free_thresh = root.Require<double>("free_thresh");
  if (!(map.thresholds.free_thresh >= 0 && map.thresholds.free_thresh <= map.thresholds.occupied_thresh &&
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
  if (!fs::exists(image_path)) ThrowInputError(where, "image '" + image_path.string() + "' does not exist");
  std::string ext = image_path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".pgm") CheckPgmHeader(image_path.string());
  const cv::Mat raw = cv::imread(image_path.string(), cv::IMREAD_UNCHANGED);
  if (raw.empty()) ThrowInputError(where, "cannot decode image '" + image_path.string() + "'");
  if (raw.depth() != CV_8U) ThrowInputError(image_path.string(), "expected an 8-bit image");
  if (raw.channels() == 1) {
    map.image = raw;
  } else {
    // map_server: the mean of the colour channels (alpha is not a colour).
    std::vector<cv::Mat> planes;
    cv::split(raw, planes);
    const int colours = std::min(3, raw.channels());
    cv::Mat sum = cv::Mat::zeros(raw.size(), CV_32S);
    for (int c = 0; c < colours; ++c) {
      cv::Mat p;
      planes[c].convertTo(p, CV_32S);
      sum += p;
    }
    sum.convertTo(map.image, CV_8U, 1.0 / colours);
  }
  return map;
}

void SaveRosMap(const std::string& yaml_path, const RosMap& map, const std::string& image_extension) {
  RequireInput(image_extension == "pgm" || image_extension == "png", yaml_path,
               "image format must be pgm or png, got '" + image_extension + "'");
  RequireInput(!map.image.empty() && map.image.type() == CV_8UC1, yaml_path,
               "expected a non-empty 8-bit single-channel map image");
  const fs::path yaml(yaml_path);
  const std::string image_name = yaml.stem().string() + "." + image_extension;
  const std::string image_path = (yaml.parent_path() / image_name).string();
  WriteViaTemporary(image_path, [&](const std::string& tmp) {
    std::vector<int> params;
    if (image_extension == "pgm") params = {cv::IMWRITE_PXM_BINARY, 1};
    return cv::imwrite(tmp, map.image, params);
  });
  std::ostringstream s;
  s << "image: " << image_name << "\n"
    << "resolution: " << Num(map.resolution) << "\n"
    << "origin: [" << Num(map.origin.x()) << ", " << Num(map.origin.y()) << ", "
    << Num(map.origin.z()) << "]\n"
    << "negate: " << (map.thresholds.negate ? 1 : 0) << "\n"
    << "occupied_thresh: " << Num(map.thresholds.occupied_thresh) << "\n"
    << "free_thresh: " << Num(map.thresholds.free_thresh) << "\n"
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
