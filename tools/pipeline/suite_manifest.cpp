#include "tools/pipeline/suite_manifest.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "sim/core/error.h"
#include "tools/pipeline/scenario_runs.h"

namespace millimap::pipeline {

const SuiteScene& SuiteManifest::Scene(const std::string& id) const {
  for (const SuiteScene& s : scenes) {
    if (s.id == id) return s;
  }
  throw InputError("suite.json: run scene '" + id + "' is not among the suite's scenes");
}

Json ManifestJson(const SuiteManifest& m) {
  Json scenes = Json::array();
  for (const SuiteScene& s : m.scenes) {
    scenes.push_back({{"id", s.id},
                      {"file", s.file},
                      {"truth", s.truth},
                      {"glass", s.glass},
                      {"source", s.source}});
  }
  Json runs = Json::array();
  for (const SuiteRun& r : m.runs) {
    Json regions = Json::object();
    for (const auto& [sensor, region] : r.regions) {
      regions[sensor] = {{"file", region.file}, {"surface_cells", region.all_surface}};
    }
    Json golden = Json::object();
    for (const auto& [sensor, figures] : r.golden) golden[sensor] = figures;
    runs.push_back({{"id", r.id},
                    {"scene", r.scene},
                    {"mode", r.mode},
                    {"seed", r.seed},
                    {"duration_s", r.duration_s},
                    {"visibility_m", VisibilityText(r.visibility_m)},
                    {"run", r.run},
                    {"regions", regions},
                    {"golden", golden}});
  }
  return {{"suite_version", m.suite_version},
          {"truth_resolution_m", m.truth_resolution_m},
          {"taus_m", m.taus_m},
          {"golden_poses", m.golden_poses},
          {"scenes", scenes},
          {"runs", runs},
          {"provenance", m.provenance}};
}

SuiteManifest ReadSuiteManifest(const std::string& suite_dir) {
  const std::string path = suite_dir + "/suite.json";
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the suite's manifest (is --suite a suite?)");
  std::ostringstream text;
  text << in.rdbuf();
  const Json json = Json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  RequireInput(json.is_object(), path, "expected a JSON object");
  std::string key;
  try {
    SuiteManifest m;
    key = "suite_version";
    m.suite_version = json.at(key).get<int>();
    RequireInput(m.suite_version == kSuiteVersion, path + ": key 'suite_version'",
                 "this millimap reads suite version " + std::to_string(kSuiteVersion) +
                     ", the suite is version " + std::to_string(m.suite_version));
    key = "truth_resolution_m";
    m.truth_resolution_m = json.at(key).get<double>();
    key = "taus_m";
    m.taus_m = json.at(key).get<std::vector<double>>();
    key = "golden_poses";
    m.golden_poses = json.at(key).get<std::string>();
    key = "scenes";
    for (const Json& s : json.at(key)) {
      m.scenes.push_back({s.at("id").get<std::string>(), s.at("file").get<std::string>(),
                          s.at("truth").get<std::string>(), s.at("glass").get<std::string>(),
                          s.at("source").get<std::string>()});
    }
    key = "runs";
    for (const Json& r : json.at(key)) {
      SuiteRun run;
      run.id = r.at("id").get<std::string>();
      run.scene = r.at("scene").get<std::string>();
      run.mode = r.at("mode").get<std::string>();
      run.seed = r.at("seed").get<uint64_t>();
      run.duration_s = r.at("duration_s").get<double>();
      run.visibility_m =
          ParseVisibilityList(r.at("visibility_m").get<std::string>(), path + ": visibility_m")
              .front();
      run.run = r.at("run").get<std::string>();
      for (const auto& [sensor, region] : r.at("regions").items()) {
        run.regions[sensor] = {region.at("file").get<std::string>(),
                               region.at("surface_cells").get<int64_t>()};
      }
      for (const auto& [sensor, figures] : r.at("golden").items()) run.golden[sensor] = figures;
      m.runs.push_back(std::move(run));
    }
    key = "provenance";
    m.provenance = json.at(key);
    return m;
  } catch (const Json::exception& e) {
    ThrowInputError(path + ": key '" + key + "'", std::string("malformed: ") + e.what());
  }
}

}  // namespace millimap::pipeline
