// `millimap radar frame`: one simulated radar frame at a pose, written as an ASCII PCD file
// (sim/recording/pcd_writer.h), e.g. for a look in CloudCompare or Open3D.
//
//   millimap radar frame --scene S --pose x,y,yaw_deg [--radar awr1443.yaml] [--height 0.3]
//                        [--seed 1] [--smoke clear|visibility=<m>|soot=<g/m^3>|smoke.yaml]
//                        --out frame.pcd
//
// The sensor stands still at (x, y, height) in the scene frame looking along yaw (degrees from
// +x toward +y); the points are in the radar frame (x forward, y left, z up).

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "mapping/occupancy_grid.h"
#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/core/number_text.h"
#include "sim/recording/pcd_writer.h"
#include "tools/commands/commands.h"
#include "tools/commands/shared_flags.h"
#include "tools/config/config_paths.h"
#include "tools/config/radar_frame_setup.h"

namespace millimap::tools {
namespace {

// "x,y,yaw" (m, m, degrees) as a sensor pose at `height`; InputError naming --pose otherwise.
Eigen::Isometry3d ParsePose(const std::string& text, double height) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string token;
  while (std::getline(stream, token, ',')) {
    const std::optional<double> v = ParseNumber(token);
    RequireInput(v.has_value(), "--pose", "'" + text + "': expected x,y,yaw (m, m, degrees)");
    values.push_back(*v);
  }
  RequireInput(values.size() == 3, "--pose", "'" + text + "': expected x,y,yaw (m, m, degrees)");
  return mapping::PlanarPose(values[0], values[1], values[2] * M_PI / 180.0, height);
}

}  // namespace

void AddRadarFrameCommand(CLI::App& app, CommandContext& context) {
  CLI::App* radar = CommandGroup(app, "radar", "Radar model: configurations and signal chain");
  CLI::App* cmd = radar->add_subcommand("frame", "Simulate one radar frame and write it as PCD");
  struct Flags {
    std::string scene, pose, out;
    std::string radar = config::BundledConfig("radar/awr1443.yaml");
    std::string smoke = "clear";
    double height = 0.3;
    uint64_t seed = 1;
  };
  auto flags = std::make_shared<Flags>();
  cmd->add_option("--scene", flags->scene, "Scene: floor plan, mesh scene or ROS map YAML")
      ->required();
  cmd->add_option("--pose", flags->pose, "Sensor pose x,y,yaw (m, m, degrees)")->required();
  AddRadarConfigFlag(cmd, &flags->radar);
  cmd->add_option("--height", flags->height, "Sensor height, m")->capture_default_str();
  cmd->add_option("--seed", flags->seed, "Thermal-noise seed")->capture_default_str();
  cmd->add_option("--smoke", flags->smoke,
                  "Smoke: clear, visibility=<m>, soot=<g/m^3> or a smoke YAML")
      ->capture_default_str();
  cmd->add_option("--out", flags->out, "Output PCD file")->required();
  cmd->callback([flags, &context] {
    const Eigen::Isometry3d pose = ParsePose(flags->pose, flags->height);
    const std::unique_ptr<config::TracedScene> scene = config::TracedScene::Load(flags->scene);
    const config::FrameRadar radar(*scene, flags->radar, flags->smoke);
    const RadarDetections detections = radar.Simulate(pose, Eigen::Vector3d::Zero(), flags->seed);
    WriteRadarPcd(flags->out, detections.points);
    MM_LOG_INFO("wrote {}: {} points", flags->out, detections.points.size());
    context.exit_code = 0;
  });
}

}  // namespace millimap::tools
