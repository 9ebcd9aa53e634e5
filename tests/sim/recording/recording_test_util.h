#pragma once
// Shared fixtures of the recording tests: a fresh temporary folder and a small valid Recording.

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>

#include "sim/core/random.h"
#include "sim/recording/recording.h"
#include "sim/recording/recording_writer.h"

#include "tests/support/test_folder.h"

namespace millimap::testing_util {

inline std::string FreshDir(const std::string& name) {
  return millimap::testing::TestFolder(name);
}

// Random float32 bit patterns of finite values, including -0, subnormals and extremes.
inline float AnyFiniteFloat(Random& random) {
  while (true) {
    const uint32_t bits = static_cast<uint32_t>(random.NextU64());
    float f;
    static_assert(sizeof f == 4);
    std::memcpy(&f, &bits, 4);
    if (std::isfinite(f)) return f;
  }
}

inline RadarFrame MakeRadarFrame(Random& random, double time, int points) {
  RadarFrame frame{time, {}};
  for (int i = 0; i < points; ++i) {
    RadarPoint p;
    p.x = AnyFiniteFloat(random);
    p.y = static_cast<float>(random.Uniform(-10, 10));
    p.z = static_cast<float>(random.Uniform(-1, 2));
    p.velocity = static_cast<float>(random.Normal(0, 1));
    p.snr_db = static_cast<float>(random.Uniform(0, 40));
    p.is_ghost = random.Bernoulli(0.3);
    p.bounces = random.UniformInt(1, 4);
    p.element = static_cast<uint32_t>(random.UniformInt(0, (1 << 24) - 1));
    p.semantic_class = static_cast<SemanticClass>(random.UniformInt(0, kNumSemanticClasses - 1));
    p.is_geometric_ghost = random.Bernoulli(0.2);
    frame.points.push_back(p);
  }
  return frame;
}

inline LidarScan MakeLidarScan(Random& random, double time, int points) {
  LidarScan scan{time, {}};
  for (int i = 0; i < points; ++i) {
    LidarPoint p{AnyFiniteFloat(random), static_cast<float>(random.Uniform(-30, 30)),
                 static_cast<float>(random.Uniform(-2, 3)), static_cast<float>(random.Uniform()),
                 random.UniformInt(-1, 15)};
    scan.points.push_back(p);
  }
  return scan;
}

inline RangeProfile MakeProfile(Random& random, double time, int bins) {
  RangeProfile profile{time, {}, static_cast<SemanticClass>(random.UniformInt(0, 4))};
  for (int i = 0; i < bins; ++i) profile.bins.push_back(AnyFiniteFloat(random));
  return profile;
}

inline PoseStamped MakePose(Random& random, double t) {
  const double a = random.Uniform(-3.14, 3.14);
  return PoseStamped{t, random.Normal(0, 5), random.Normal(0, 5), 0.3, 0,
                     0, std::sin(a / 2),     std::cos(a / 2)};
}

inline RecordingHeader MakeHeader() {
  RecordingHeader h;
  h.scene = "scenes/test \"quoted\" scene.yaml";
  h.seed = 1234567890123ull;
  h.smoke_extinction_per_m = 0.75;
  h.smoke = "uniform";
  h.mode = "robot";
  h.source = "test";
  h.radar.present = h.lidar.present = h.profiles.present = true;
  h.radar.sensor = "TI AWR1443";
  h.radar.rate_hz = 10;
  h.radar.extrinsic = SensorExtrinsic::FromNumbers({0.2, 0, 0.3, 0, 0, 0, 1}, "test header");
  h.lidar.sensor = "Velodyne VLP-16";
  h.lidar.rate_hz = 10;
  h.profiles.rate_hz = 10;
  h.profiles.unit = "dB";
  h.profiles.bin_size_m = 0.04;
  return h;
}

// Writes a small recording of `frames` frames per stream with seed `seed`; returns what it wrote.
struct WrittenRecording {
  std::vector<RadarFrame> radar;
  std::vector<LidarScan> lidar;
  std::vector<RangeProfile> profiles;
  std::vector<PoseStamped> truth, odom;
};

inline WrittenRecording WriteSmallRecording(const std::string& dir, uint64_t seed, int frames,
                                            bool finish = true, double checkpoint_s = 0) {
  Random random(seed);
  WrittenRecording w;
  RecordingWriter writer(dir, MakeHeader(), RecordingWriterOptions{checkpoint_s});
  for (int i = 0; i < frames; ++i) {
    const double t = 0.1 * i;
    w.radar.push_back(MakeRadarFrame(random, t, random.UniformInt(0, 20)));
    w.lidar.push_back(MakeLidarScan(random, t, random.UniformInt(0, 50)));
    w.profiles.push_back(MakeProfile(random, t, 64));
    w.truth.push_back(MakePose(random, t));
    w.odom.push_back(MakePose(random, t));
    writer.WriteRadar(w.radar.back());
    writer.WriteLidar(w.lidar.back());
    writer.WriteProfile(w.profiles.back());
    writer.AddTruthPose(w.truth.back());
    writer.AddOdomPose(w.odom.back());
  }
  if (finish) writer.Finish();
  return w;
}

}  // namespace millimap::testing_util
