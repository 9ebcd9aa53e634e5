#pragma once
// The data a run records, as plain types: radar frames, lidar scans, range profiles and stamped
// poses, plus the header that describes a Recording directory. The on-disk layout (written by
// RecordingWriter, read by RecordingReader) is:
//
//   <dir>/recording.yaml        header: format, version, complete, scene, seed, smoke, streams
//                               (fields with name, type, unit; rate, sensor, config, extrinsic,
//                               frames written), pose counts
//   <dir>/poses_truth.txt       "time x y z qx qy qz qw" per line (TUM trajectory format)
//   <dir>/poses_odom.txt        same, the drifting odometry estimate
//   <dir>/imu.txt               optional: "time wx wy wz ax ay az" per line (body frame)
//   <dir>/radar/index.txt       "time records" per line, line i describes radar/<i>.bin
//   <dir>/radar/000000.bin      float32 little-endian records, fields in header order
//                               (KITTI velodyne style: no header, record count = size / 4 / fields)
//   <dir>/lidar/index.txt, lidar/000000.bin       the same for lidar scans
//   <dir>/profiles/index.txt    "time bins label" per line
//   <dir>/profiles/000000.bin   float32 array of the profile's bins
//   <dir>/radar_images/index.txt  "time pixels" per line
//   <dir>/radar_images/000000.png 8-bit grey image per radar frame (RadarHD's range-azimuth image)
//
// Points are in the sensor frame (REP-103: x forward, y left, z up; metres). Poses are of the
// body (robot base or hand-held rig) in the world/map frame; `extrinsic` in a stream's header is
// the sensor's pose in the body frame. Times are seconds from the start of the run.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/core/semantic_class.h"
#include "sim/recording/sensor_extrinsic.h"

namespace millimap {

// One detected radar point. The label fields are known only in simulation; importers of real
// data leave them at their defaults.
struct RadarPoint {
  float x = 0, y = 0, z = 0;  // position in the radar frame, m
  float velocity = 0;         // radial velocity, m/s, positive moving away from the sensor
  float snr_db = 0;           // detection signal-to-noise ratio, dB
  // Sim-only labels.
  bool is_ghost = false;  // multipath ghost: most of its cell's power came over paths of two or
                          // more bounces (the primary label, from the paths)
  int bounces = 1;        // surface interactions on the path (1 = direct echo)
  uint32_t element = 0;   // element index of the last surface touched (< 2^24, see below)
  SemanticClass semantic_class = SemanticClass::kOther;  // class of the last surface touched
  // Geometric ghost label (a map's view, as papers on real data use it): the line of sight
  // crosses an opaque vertical surface first, or no vertical surface lies within the ghost
  // distance (sim/radar/geometric_ghost_label.h).
  bool is_geometric_ghost = false;

  bool operator==(const RadarPoint& o) const;
  std::string ToString() const;
};

struct RadarFrame {
  double time = 0;  // s
  std::vector<RadarPoint> points;
  bool operator==(const RadarFrame& o) const { return time == o.time && points == o.points; }
};

// One lidar return.
struct LidarPoint {
  float x = 0, y = 0, z = 0;  // position in the lidar frame, m
  float intensity = 0;        // return intensity, 0..1 (KITTI reflectance convention)
  int ring = -1;              // laser channel (0 = lowest beam); -1 when unknown (imported data)

  bool operator==(const LidarPoint& o) const;
  std::string ToString() const;
};

struct LidarScan {
  double time = 0;  // s
  std::vector<LidarPoint> points;
  bool operator==(const LidarScan& o) const { return time == o.time && points == o.points; }
};

// One radar range profile (e.g. for the surface classifier), with the class of the surface the
// sensor faces.
struct RangeProfile {
  double time = 0;          // s
  std::vector<float> bins;  // one value per range bin (unit in the stream header, e.g. dB)
  SemanticClass label = SemanticClass::kOther;
  bool operator==(const RangeProfile& o) const {
    return time == o.time && bins == o.bins && label == o.label;
  }
};

// One 8-bit grey image per radar frame: RadarHD's polar range-azimuth image (rows: range, columns:
// azimuth; sim/radar/detection/range_azimuth_image.h), stored as PNG.
struct RadarImage {
  double time = 0;  // s
  int rows = 0, columns = 0;
  std::vector<uint8_t> pixels;  // row-major, rows * columns
  bool operator==(const RadarImage& o) const {
    return time == o.time && rows == o.rows && columns == o.columns && pixels == o.pixels;
  }
};

// A stamped 3-D pose, quaternion (x, y, z, w) as in ROS and the TUM format.
struct PoseStamped {
  double t = 0;                // s
  double x = 0, y = 0, z = 0;  // position, m
  double qx = 0, qy = 0, qz = 0, qw = 1;
  bool operator==(const PoseStamped& o) const;
  std::string ToString() const;
};

// One inertial measurement in the body frame (REP-103 axes), as real rigs record it.
struct ImuSample {
  double t = 0;                   // s
  double wx = 0, wy = 0, wz = 0;  // angular velocity, rad/s (wz: yaw rate, + counter-clockwise)
  double ax = 0, ay = 0, az = 0;  // linear acceleration, m/s^2 (gravity included, as IMUs report)
  bool operator==(const ImuSample& o) const;
};

// One float32 field of a stream's records.
struct FieldSpec {
  std::string name;              // e.g. "x"
  std::string type = "float32";  // only float32 is written
  std::string unit;              // e.g. "m", "m/s", "dB", "1" for dimensionless, "id"
  bool operator==(const FieldSpec& o) const {
    return name == o.name && type == o.type && unit == o.unit;
  }
};

// The record layouts this project writes.
const std::vector<FieldSpec>& RadarFields();    // x y z velocity snr_db is_ghost bounces element
                                                // class ghost_geometric (class = SemanticClass)
const std::vector<FieldSpec>& LidarFields();    // x y z intensity ring (ring -1 = unknown)
const std::vector<FieldSpec>& ProfileFields();  // value (unit from StreamInfo::unit)
const std::vector<FieldSpec>& RadarImageFields();  // intensity (uint8, PNG pixels)

// Description of one sensor stream in the header.
struct StreamInfo {
  bool present = false;           // the stream is recorded
  std::string sensor;             // e.g. "TI AWR1443", "Velodyne VLP-16"
  std::string config;             // path of the sensor config used, or empty
  double rate_hz = 0;             // nominal frame rate, Hz
  SensorExtrinsic extrinsic;      // the sensor's pose in the body (identity by default)
  std::string unit;               // profiles only: unit of a bin value, e.g. "dB"
  double bin_size_m = 0;          // profiles only: range per bin, m
  int rows = 0, columns = 0;      // radar_images only: the size of every image
  size_t frames = 0;              // frames written (and described by index.txt)
  std::vector<FieldSpec> fields;  // record layout; the writer fills the default layout when empty
};

// Everything recording.yaml says.
struct RecordingHeader {
  std::string scene;                  // scene file or name
  uint64_t seed = 0;                  // seed of the run
  double smoke_extinction_per_m = 0;  // optical extinction alpha of smoke, 1/m (0 = clear)
  std::string smoke;                  // free description of the smoke field, e.g. "uniform"
  std::string mode;                   // trajectory mode: "robot", "handheld", "survey", ...
  std::string source;  // "millimap simulate", "kitti import", "ros1 bag import FILE", ...
  StreamInfo radar, lidar, profiles;
  StreamInfo radar_images;  // RadarHD's range-azimuth image of each radar frame
  size_t poses_truth = 0;  // lines in poses_truth.txt
  size_t poses_odom = 0;   // lines in poses_odom.txt
  size_t imu = 0;          // lines in imu.txt (0: no IMU, no file)
  bool complete = false;   // false while writing or after an interrupted run

  std::string ToString() const;
};

// File names inside a Recording directory.
constexpr const char* kRecordingHeaderFile = "recording.yaml";
constexpr const char* kPosesTruthFile = "poses_truth.txt";
constexpr const char* kPosesOdomFile = "poses_odom.txt";
constexpr const char* kImuFile = "imu.txt";
constexpr const char* kRadarDir = "radar";
constexpr const char* kLidarDir = "lidar";
constexpr const char* kProfilesDir = "profiles";
constexpr const char* kRadarImagesDir = "radar_images";
constexpr const char* kIndexFile = "index.txt";
// "000042.bin" for frame 42.
std::string FrameFileName(size_t index);
// "000042.png" for image 42.
std::string ImageFileName(size_t index);

}  // namespace millimap
