#include "sim/recording/recording_header.h"

#include <yaml-cpp/yaml.h>

#include <sstream>

#include "sim/core/config_node.h"
#include "sim/core/error.h"
#include "sim/core/number_text.h"

namespace millimap {
namespace {

// A YAML double-quoted scalar.
std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

void WriteStream(std::ostringstream& y, const char* name, const char* directory,
                 const StreamInfo& s) {
  y << "  " << name << ":\n";
  y << "    directory: " << directory << "\n";
  y << "    frames: " << s.frames << "\n";
  y << "    rate_hz: " << FormatNumber(s.rate_hz) << "\n";
  y << "    sensor: " << Quote(s.sensor) << "\n";
  y << "    config: " << Quote(s.config) << "\n";
  y << "    extrinsic: [";
  const std::vector<double> extrinsic = s.extrinsic.Numbers();
  for (size_t i = 0; i < extrinsic.size(); ++i) {
    y << (i ? ", " : "") << FormatNumber(extrinsic[i]);
  }
  y << "]\n";
  y << "    unit: " << Quote(s.unit) << "\n";
  y << "    bin_size_m: " << FormatNumber(s.bin_size_m) << "\n";
  if (s.rows > 0) y << "    rows: " << s.rows << "\n    columns: " << s.columns << "\n";
  y << "    fields:\n";
  for (const FieldSpec& f : s.fields) {
    y << "      - {name: " << Quote(f.name) << ", type: " << Quote(f.type)
      << ", unit: " << Quote(f.unit) << "}\n";
  }
}

// `image`: the radar_images stream, whose one field is the PNGs' uint8 pixel and whose size
// (rows, columns) is given.
StreamInfo ParseStream(const ConfigNode& node, const char* directory, bool image = false) {
  node.RequireMap();
  if (image) {
    node.RejectUnknownKeys({"directory", "frames", "rate_hz", "sensor", "config", "extrinsic",
                            "unit", "bin_size_m", "rows", "columns", "fields"});
  } else {
    node.RejectUnknownKeys({"directory", "frames", "rate_hz", "sensor", "config", "extrinsic",
                            "unit", "bin_size_m", "fields"});
  }
  StreamInfo s;
  s.present = true;
  if (node.Require<std::string>("directory") != directory) {
    node["directory"].Fail(std::string("expected '") + directory + "'");
  }
  s.frames = node.Require<uint64_t>("frames");
  s.rate_hz = node.Get<double>("rate_hz", 0);
  s.sensor = node.Get<std::string>("sensor", "");
  s.config = node.Get<std::string>("config", "");
  if (node.Has("extrinsic")) {  // absent: the identity
    const ConfigNode extrinsic = node["extrinsic"];
    s.extrinsic =
        SensorExtrinsic::FromNumbers(extrinsic.As<std::vector<double>>(), extrinsic.Where());
  }
  s.unit = node.Get<std::string>("unit", "");
  s.bin_size_m = node.Get<double>("bin_size_m", 0);
  if (image) {
    s.rows = node.Require<int>("rows");
    s.columns = node.Require<int>("columns");
    if (s.rows < 1) node["rows"].Fail("expected >= 1");
    if (s.columns < 1) node["columns"].Fail("expected >= 1");
  }
  const std::string pixel_type = image ? "uint8" : "float32";
  const ConfigNode fields = node["fields"];
  fields.RequireSequence();
  if (fields.size() == 0) fields.Fail("expected at least one field");
  for (size_t i = 0; i < fields.size(); ++i) {
    const ConfigNode f = fields.At(i);
    f.RequireMap();
    f.RejectUnknownKeys({"name", "type", "unit"});
    FieldSpec spec{f.Require<std::string>("name"), f.Get<std::string>("type", pixel_type),
                   f.Get<std::string>("unit", "")};
    if (spec.type != pixel_type) {
      f["type"].Fail("expected " + pixel_type + ", got '" + spec.type + "'");
    }
    for (const FieldSpec& earlier : s.fields) {
      if (earlier.name == spec.name) f["name"].Fail("field '" + spec.name + "' appears twice");
    }
    s.fields.push_back(spec);
  }
  return s;
}

size_t ParsePoses(const ConfigNode& poses, const char* key, const char* file) {
  const ConfigNode p = poses[key];
  if (p.IsNull()) return 0;
  p.RequireMap();
  p.RejectUnknownKeys({"file", "count", "columns"});
  if (p.Require<std::string>("file") != file) p["file"].Fail(std::string("expected ") + file);
  return p.Require<uint64_t>("count");
}

RecordingHeader ParseHeaderNode(const ConfigNode& root) {
  root.RequireMap();
  root.RejectUnknownKeys({"format", "version", "complete", "source", "scene", "seed", "mode",
                          "smoke", "poses", "imu", "streams"});
  if (root.Require<std::string>("format") != kRecordingFormatName) {
    root["format"].Fail(std::string("expected ") + kRecordingFormatName);
  }
  if (root.Require<int>("version") != kRecordingFormatVersion) {
    root["version"].Fail("unsupported version (this build reads version " +
                         std::to_string(kRecordingFormatVersion) + ")");
  }
  RecordingHeader h;
  h.complete = root.Require<bool>("complete");
  h.source = root.Get<std::string>("source", "");
  h.scene = root.Get<std::string>("scene", "");
  h.seed = root.Get<uint64_t>("seed", 0);
  h.mode = root.Get<std::string>("mode", "");
  if (root.Has("smoke")) {
    const ConfigNode smoke = root["smoke"];
    smoke.RequireMap();
    smoke.RejectUnknownKeys({"extinction_per_m", "description"});
    h.smoke_extinction_per_m = smoke.Get<double>("extinction_per_m", 0);
    h.smoke = smoke.Get<std::string>("description", "");
  }
  if (root.Has("poses")) {
    const ConfigNode poses = root["poses"];
    poses.RequireMap();
    poses.RejectUnknownKeys({"truth", "odom"});
    h.poses_truth = ParsePoses(poses, "truth", kPosesTruthFile);
    h.poses_odom = ParsePoses(poses, "odom", kPosesOdomFile);
  }
  if (root.Has("imu")) {
    const ConfigNode imu = root["imu"];
    imu.RequireMap();
    imu.RejectUnknownKeys({"file", "count", "columns"});
    if (imu.Require<std::string>("file") != kImuFile) {
      imu["file"].Fail(std::string("expected ") + kImuFile);
    }
    h.imu = imu.Require<uint64_t>("count");
  }
  if (root.Has("streams")) {
    const ConfigNode streams = root["streams"];
    streams.RequireMap();
    streams.RejectUnknownKeys({"radar", "lidar", "profiles", "radar_images"});
    if (streams.Has("radar")) h.radar = ParseStream(streams["radar"], kRadarDir);
    if (streams.Has("lidar")) h.lidar = ParseStream(streams["lidar"], kLidarDir);
    if (streams.Has("profiles")) h.profiles = ParseStream(streams["profiles"], kProfilesDir);
    if (streams.Has("radar_images")) {
      h.radar_images = ParseStream(streams["radar_images"], kRadarImagesDir, true);
      if (h.radar_images.fields.size() != 1) {
        streams["radar_images"]["fields"].Fail("expected one field, the uint8 pixel");
      }
    }
  }
  return h;
}

}  // namespace

std::string HeaderToYaml(const RecordingHeader& h) {
  std::ostringstream y;
  y << "# millimap Recording header: the layout is described in sim/recording/recording.h\n";
  y << "format: " << kRecordingFormatName << "\n";
  y << "version: " << kRecordingFormatVersion << "\n";
  y << "complete: " << (h.complete ? "true" : "false") << "\n";
  y << "source: " << Quote(h.source) << "\n";
  y << "scene: " << Quote(h.scene) << "\n";
  y << "seed: " << h.seed << "\n";
  y << "mode: " << Quote(h.mode) << "\n";
  y << "smoke: {extinction_per_m: " << FormatNumber(h.smoke_extinction_per_m)
    << ", description: " << Quote(h.smoke) << "}\n";
  const char* columns = "columns: [t, x, y, z, qx, qy, qz, qw]";
  y << "poses:\n";
  y << "  truth: {file: " << kPosesTruthFile << ", count: " << h.poses_truth << ", " << columns
    << "}\n";
  y << "  odom: {file: " << kPosesOdomFile << ", count: " << h.poses_odom << ", " << columns
    << "}\n";
  if (h.imu > 0) {
    y << "imu: {file: " << kImuFile << ", count: " << h.imu
      << ", columns: [t, wx, wy, wz, ax, ay, az]}  # body frame: rad/s, m/s^2\n";
  }
  if (h.radar.present || h.lidar.present || h.profiles.present || h.radar_images.present) {
    y << "streams:\n";
    if (h.radar.present) WriteStream(y, "radar", kRadarDir, h.radar);
    if (h.lidar.present) WriteStream(y, "lidar", kLidarDir, h.lidar);
    if (h.profiles.present) WriteStream(y, "profiles", kProfilesDir, h.profiles);
    if (h.radar_images.present) {
      WriteStream(y, "radar_images", kRadarImagesDir, h.radar_images);
    }
  }
  return y.str();
}

RecordingHeader ParseHeader(const std::string& text, const std::string& file) {
  try {
    return ParseHeaderNode(ConfigNode::FromString(text, file));
  } catch (const YAML::Exception& e) {  // e.g. a complex key that is not a string
    ThrowInputError(file, std::string("malformed YAML: ") + e.what());
  }
}

}  // namespace millimap
