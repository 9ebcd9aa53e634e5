// `millimap import bag|mcap|db3|ti-uart FILE --out RUN ...`: real recordings into Recordings
// (sim/recording/README.md states the data contract every importer keeps).
//
//   import bag   FILE.bag                ROS 1 (rosbag_storage: none, bz2, lz4 chunks)
//   import mcap  FILE.mcap | BAG_FOLDER  ROS 2, MCAP storage
//   import db3   FILE.db3 | BAG_FOLDER   ROS 2, SQLite storage
//   import ti-uart CAPTURE [--cfg X.cfg] TI mmWave SDK demo UART capture
//
// Bags: with no topic given the topics are listed and the only candidate of each role taken
// (sim/recording/import/ros_topic_selection.h). Where a run ends up without odometry and its
// radar measures radial velocity, poses_odom is made from radar ego-motion
// (mapping/ego_motion/radar_odometry.h), with the IMU's yaw rate where the bag has one.
// --cfg (the TI .cfg the radar ran with) gives the Doppler's ambiguity and bin to it; for
// ti-uart it is required (frame period, range bin, velocity bin) and defaults to the capture's
// name with .cfg beside it.
// This file is built into millimap-import, which `millimap` starts for these commands, so that
// only imports load the ROS 1 libraries.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "mapping/ego_motion/radar_odometry.h"
#include "sim/core/error.h"
#include "sim/core/log.h"
#include "sim/radar/config/ti_cfg_import.h"
#include "sim/recording/import/ros1/ros1_bag_source.h"
#include "sim/recording/import/ros2_bag_source.h"
#include "sim/recording/import/ros_bag_import.h"
#include "sim/recording/import/ti_uart_import.h"
#include "sim/recording/recording_reader.h"
#include "sim/recording/recording_update.h"
#include "tools/cli/number_checks.h"
#include "tools/import_commands/import_commands.h"

namespace millimap::tools {
namespace {

namespace fs = std::filesystem;

struct ImportFlags {
  std::string file, out, cfg;
  std::string radar_topic, lidar_topic, odom_topic, imu_topic, base_frame;
  std::string radar_intensity = "ignore";
  double lidar_intensity_scale = LidarCloudOptions{}.intensity_scale;
  bool salvage = false, no_ego_motion = false, force = false;
};

void RequireFreshOutput(const ImportFlags& flags) {
  if (fs::exists(flags.out) && !fs::is_empty(flags.out)) {
    RequireInput(flags.force, flags.out,
                 "output folder exists and is not empty (use --force to replace it)");
    fs::remove_all(flags.out);
  }
}

std::optional<RadarConfig> LoadCfg(const std::string& path) {
  if (path.empty()) return std::nullopt;
  return ImportTiCfgFile(path).config;
}

// poses_odom from radar ego-motion where the run has none and its radar measures velocity.
void AddEgoMotionOdometry(const std::string& run_dir, const std::optional<RadarConfig>& cfg,
                          bool disabled) {
  const RecordingReader run = RecordingReader::Open(run_dir);
  if (disabled || !run.odom_poses().empty() || !run.header().radar.present) return;
  bool velocity = false;
  for (const FieldSpec& f : run.header().radar.fields) velocity |= f.name == "velocity";
  if (!velocity) {
    MM_LOG_WARN("{}: no odometry, and the radar has no velocity field for ego-motion", run_dir);
    return;
  }
  mapping::RadarOdometryOptions options;
  if (cfg)
    options.ego =
        mapping::EgoVelocityOptionsForRadar(cfg->MaxVelocity(), cfg->VelocityResolution());
  const mapping::RadarOdometry odometry = mapping::EstimateRadarOdometry(run, options);
  ReplaceOdomPoses(run_dir, odometry.poses);
  MM_LOG_INFO("{}: poses_odom: {}", run_dir, odometry.ToString());
  if (odometry.yaw_rate_source == mapping::YawRateSource::kNone) {
    MM_LOG_WARN("{}: no IMU and the radar sits at the body origin: the heading is not tracked",
                run_dir);
  }
}

void AddCommonFlags(CLI::App* cmd, ImportFlags& flags, const char* file_help) {
  cmd->add_option("file", flags.file, file_help)->required();
  cmd->add_option("--out", flags.out, "Recording directory to write")->required();
  cmd->add_option("--cfg", flags.cfg, "The TI .cfg the radar ran with (Doppler ambiguity, bins)");
  cmd->add_flag("--salvage", flags.salvage,
                "Import the whole frames of a damaged file and say how many were dropped");
  cmd->add_flag("--no-ego-motion", flags.no_ego_motion,
                "Do not make poses_odom from radar ego-motion when the recording has none");
  cmd->add_flag("--force", flags.force, "Replace a non-empty output folder");
}

using SourceOpener = std::unique_ptr<RosBagSource> (*)(const std::string& path);

void AddRosImport(CLI::App* group, CommandContext& context, const char* name,
                  const char* description, const char* file_help, SourceOpener open) {
  CLI::App* cmd = group->add_subcommand(name, description);
  auto flags = std::make_shared<ImportFlags>();
  AddCommonFlags(cmd, *flags, file_help);
  cmd->add_option("--radar-topic", flags->radar_topic, "Radar PointCloud2 topic");
  cmd->add_option("--lidar-topic", flags->lidar_topic, "Lidar PointCloud2 or LaserScan topic");
  cmd->add_option("--odom-topic", flags->odom_topic, "nav_msgs/Odometry topic");
  cmd->add_option("--imu-topic", flags->imu_topic, "sensor_msgs/Imu topic");
  cmd->add_option("--base-frame", flags->base_frame,
                  "The body frame (default: the odometry's child frame, base_link, the radar's)");
  cmd->add_option("--radar-intensity", flags->radar_intensity,
                  "What the radar's intensity field is: snr (SNR in dB, ti_mmwave_rospkg with SDK "
                  "3.x) or ignore (default; SDK 2.x's 10 log10(peak + 1) is no SNR)")
      ->check(CLI::IsMember({"snr", "ignore"}));
  cmd->add_option("--lidar-intensity-scale", flags->lidar_intensity_scale,
                  "Factor to the Recording's 0..1 intensity (default 1/255, Velodyne's byte)")
      ->check(Above(0));
  cmd->callback([flags, open, &context] {
    RequireFreshOutput(*flags);
    const std::optional<RadarConfig> cfg = LoadCfg(flags->cfg);
    RosImportOptions options;
    options.topics = {flags->radar_topic, flags->lidar_topic, flags->odom_topic, flags->imu_topic};
    options.base_frame = flags->base_frame;
    options.radar.intensity_is_snr_db = flags->radar_intensity == "snr";
    options.lidar.intensity_scale = flags->lidar_intensity_scale;
    options.salvage = flags->salvage;
    std::unique_ptr<RosBagSource> source = open(flags->file);
    const RosImportResult r = ImportRosBag(*source, options, flags->out);
    std::printf("%s: %zu topics\n%s", flags->file.c_str(), r.topics.size(),
                FormatTopicList(r.topics).c_str());
    const RosTopicChoice& c = r.chosen;
    std::printf("radar: %s  lidar: %s  odometry: %s  imu: %s  body frame: %s\n",
                c.radar.empty() ? "-" : c.radar.c_str(), c.lidar.empty() ? "-" : c.lidar.c_str(),
                c.odom.empty() ? (r.odom_from_tf ? "(tf)" : "-") : c.odom.c_str(),
                c.imu.empty() ? "-" : c.imu.c_str(), r.body_frame.c_str());
    if (r.record_time_frames > 0) {
      MM_LOG_INFO("{} frames had header stamps of zero: timed by the bag's record time",
                  r.record_time_frames);
    }
    if (r.out_of_order_frames > 0) {
      MM_LOG_WARN("{} frames whose time went back were skipped", r.out_of_order_frames);
    }
    if (r.dropped_messages > 0) {
      MM_LOG_WARN("salvage: dropped {} unreadable messages (first: {})", r.dropped_messages,
                  r.first_drop);
    }
    AddEgoMotionOdometry(flags->out, cfg, flags->no_ego_motion);
    MM_LOG_INFO("wrote {}: {} radar frames, {} lidar scans", flags->out, r.header.radar.frames,
                r.header.lidar.frames);
    context.exit_code = 0;
  });
}

void AddTiUartImport(CLI::App* group, CommandContext& context) {
  CLI::App* cmd = group->add_subcommand(
      "ti-uart", "A TI mmWave demo UART capture (points, side info, range profiles)");
  auto flags = std::make_shared<ImportFlags>();
  AddCommonFlags(cmd, *flags, "The captured UART byte stream");
  cmd->callback([flags, &context] {
    RequireFreshOutput(*flags);
    std::string cfg_path = flags->cfg;
    if (cfg_path.empty()) {
      cfg_path = fs::path(flags->file).replace_extension(".cfg").string();
      RequireInput(fs::exists(cfg_path), flags->file,
                   "needs the .cfg the radar ran with (frame period, range and velocity bins): "
                   "pass --cfg (" + cfg_path + " does not exist)");
    }
    const RadarConfig cfg = ImportTiCfgFile(cfg_path).config;
    TiUartImportOptions options;
    options.capture = flags->file;
    options.cfg_path = cfg_path;
    options.frame_period_s = cfg.frame.period_ms * 1e-3;
    options.range_bin_m = cfg.RangeBinSize();
    options.velocity_resolution_mps = cfg.VelocityResolution();
    options.range_fft_size = cfg.RangeFftSize();
    options.salvage = flags->salvage;
    const TiUartImportResult r = ImportTiUart(options, flags->out);
    std::printf("%s: %llu frames, %s, SDK %d.x, %s%s\n", flags->file.c_str(),
                static_cast<unsigned long long>(r.frames), r.header.radar.sensor.c_str(),
                r.sdk_major, r.header.profiles.present ? "range profiles" : "no range profiles",
                r.sdk_major < 3 ? ", no SNR (SDK 2.x sends none)" : "");
    if (r.skipped_leading_bytes > 0) {
      MM_LOG_INFO("skipped {} bytes before the first frame", r.skipped_leading_bytes);
    }
    if (r.dropped_frames > 0) {
      MM_LOG_WARN("salvage: dropped {} frames (first: {})", r.dropped_frames, r.first_drop);
    }
    AddEgoMotionOdometry(flags->out, cfg, flags->no_ego_motion);
    context.exit_code = 0;
  });
}

std::unique_ptr<RosBagSource> OpenMcap(const std::string& path) {
  return OpenRos2Bag(path, Ros2Storage::kMcap);
}
std::unique_ptr<RosBagSource> OpenDb3(const std::string& path) {
  return OpenRos2Bag(path, Ros2Storage::kSqlite);
}

}  // namespace

void AddImportCommands(CLI::App& app, CommandContext& context) {
  CLI::App* group =
      CommandGroup(app, "import", "Import real recordings (ROS 1 and 2 bags, TI UART captures)");
  AddRosImport(group, context, "bag", "A ROS 1 bag (rosbag_storage: none, bz2, lz4 chunks)",
               "The .bag file", &OpenRos1Bag);
  AddRosImport(group, context, "mcap", "A ROS 2 bag in MCAP storage (file or bag folder)",
               "The .mcap file or the bag folder", &OpenMcap);
  AddRosImport(group, context, "db3", "A ROS 2 bag in SQLite storage (file or bag folder)",
               "The .db3 file or the bag folder", &OpenDb3);
  AddTiUartImport(group, context);
}

}  // namespace millimap::tools
