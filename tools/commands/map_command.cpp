// `millimap map`: an occupancy grid from one recorded run (mapping/recording_mapper.h), saved as
// a ROS map_server map: map.yaml plus map.png beside it, both written atomically.
//
//   millimap map --run RUN --sensor radar|lidar [--poses odom|truth] [--resolution 0.1]
//                [--radius 6] --out map.yaml

#include <memory>
#include <string>

#include "mapping/recording_mapper.h"
#include "sim/core/log.h"
#include "sim/core/progress.h"
#include "sim/core/ros_map_io.h"
#include "sim/recording/recording_reader.h"
#include "tools/commands/commands.h"

namespace millimap::tools {

void AddMapCommand(CLI::App& app, CommandContext& /*context*/) {
  struct Flags {
    std::string run, sensor, poses = "odom", out;
    double resolution = 0.1;
    double radius = 6.0;
    bool allow_incomplete = false;
  };
  auto flags = std::make_shared<Flags>();
  CLI::App* cmd =
      app.add_subcommand("map", "Build an occupancy grid (ROS map) from a recorded run");
  cmd->add_option("--run", flags->run, "Recording directory")->required();
  cmd->add_option("--sensor", flags->sensor, "Stream to map: radar or lidar")->required();
  cmd->add_option("--poses", flags->poses, "Poses: odom (odometry, default) or truth");
  cmd->add_option("--resolution", flags->resolution, "Cell size, m (default 0.1)");
  cmd->add_option("--radius", flags->radius, "Radar sensing radius, m (default 6)");
  cmd->add_option("--out", flags->out, "Output map YAML; the PNG image is written beside it")
      ->required();
  AddAllowIncompleteFlag(cmd, &flags->allow_incomplete);
  cmd->callback([flags] {
    mapping::RecordingMapOptions options;
    options.sensor = mapping::ParseMapSensor(flags->sensor, "--sensor");
    options.poses = mapping::ParsePoseSource(flags->poses, "--poses");
    options.resolution = flags->resolution;
    options.radar_sensing_radius = flags->radius;
    const RecordingReader reader =
        RecordingReader::Open(flags->run, AllowIncomplete(flags->allow_incomplete));
    const size_t frames = options.sensor == mapping::MapSensor::kRadar ? reader.num_radar_frames()
                                                                       : reader.num_lidar_scans();
    Progress progress("map " + flags->run, frames);
    const mapping::RecordingMap map = mapping::MapRecording(reader, options, &progress);
    progress.Finish();
    SaveRosMap(flags->out, map.grid.ToRosMap(), "png");
    MM_LOG_INFO("{}: {} -> {}", flags->run, map.ToString(), flags->out);
  });
}

}  // namespace millimap::tools
