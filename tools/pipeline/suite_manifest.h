#pragma once
// The manifest of a frozen evaluation suite (`millimap suite export`, `suite score`):
// DIR/suite.json lists its scenes with their true maps, its runs (scene, route mode, seed,
// duration, smoke visibility) with the observed region of each sensor, and the golden figures
// of our own raw radar and lidar maps of each run; its provenance says which code and settings
// made it. Every path in it is relative to DIR, so a suite can be moved and shared.
//
//   DIR/suite.json
//   DIR/scenes/<scene>.yaml            floor plans
//   DIR/truth/<scene>.yaml, .png       true maps (map_saver pixels), <scene>_glass.png beside
//   DIR/runs/<run>/                    Recordings
//   DIR/regions/<run>_<sensor>.yaml    observed regions (occupied = surface seen, free = crossed)
//   DIR/golden/<sensor>/<run>.yaml     our maps the golden figures score

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sim/core/json.h"

namespace millimap::pipeline {

constexpr int kSuiteVersion = 1;

struct SuiteScene {
  std::string id;
  std::string file;    // floor plan, relative to the suite
  std::string truth;   // true map YAML
  std::string glass;   // glass mask PNG
  std::string source;  // how it was made, e.g. "scene generate --style office --seed 7"
};

struct SuiteRegion {
  std::string file;         // observed region YAML
  int64_t all_surface = 0;  // the truth's faces this sensor can see at all (coverage's denominator)
};

struct SuiteRun {
  std::string id, scene, mode;
  uint64_t seed = 0;
  double duration_s = 0;
  double visibility_m = 0;                     // inf: clear air
  std::string run;                             // Recording folder
  std::map<std::string, SuiteRegion> regions;  // by sensor: "lidar", "radar"
  std::map<std::string, Json> golden;          // by sensor: EvaluationJson of our map
};

struct SuiteManifest {
  int suite_version = kSuiteVersion;
  double truth_resolution_m = 0.1;
  std::vector<double> taus_m{0.1, 0.2};
  std::string golden_poses = "odom";
  std::vector<SuiteScene> scenes;
  std::vector<SuiteRun> runs;
  Json provenance;

  const SuiteScene& Scene(const std::string& id) const;  // InputError when absent
};

Json ManifestJson(const SuiteManifest& manifest);

// Reads DIR/suite.json; InputError naming the file and key for a missing or malformed entry or
// another suite_version.
SuiteManifest ReadSuiteManifest(const std::string& suite_dir);

}  // namespace millimap::pipeline
