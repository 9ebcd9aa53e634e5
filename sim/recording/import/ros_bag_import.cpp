#include "sim/recording/import/ros_bag_import.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "sim/core/error.h"
#include "sim/recording/import/tf_tree.h"
#include "sim/recording/recording_writer.h"

namespace millimap {
namespace {

// Header stamp, or the record time where the driver left the stamp at zero.
double MessageTime(const RosHeader& header, double record_time, bool* used_record_time) {
  const bool unset = header.stamp == 0;
  if (used_record_time) *used_record_time = unset;
  return unset ? record_time : header.stamp;
}

PoseStamped ToPose(double time, const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  const Eigen::Vector3d x = t.translation();
  return PoseStamped{time, x.x(), x.y(), x.z(), q.x(), q.y(), q.z(), q.w()};
}

double RateHz(const std::vector<RosTopic>& topics, const std::string& name) {
  for (const RosTopic& t : topics) {
    if (t.name == name && t.messages > 1 && t.last_time > t.first_time) {
      return static_cast<double>(t.messages - 1) / (t.last_time - t.first_time);
    }
  }
  return 0;
}

// What pass one (transforms, odometry, IMU) and the first sensor messages tell.
struct BagContext {
  TfTree tf;
  std::vector<std::pair<double, RosOdometry>> odometry;  // (time, message)
  std::vector<std::pair<double, RosImu>> imu;
  std::string radar_frame, lidar_frame;
  std::optional<double> first_time;
  CloudFieldsPresent radar_fields, lidar_fields;
  void SeeTime(double t) { first_time = std::min(first_time.value_or(t), t); }
};

void ReadTransformsOdometryImu(RosBagSource& source, const RosTopicChoice& chosen, bool salvage,
                               BagContext* context, RosImportResult* result) {
  std::vector<std::string> topics = chosen.tf_dynamic;
  topics.insert(topics.end(), chosen.tf_static.begin(), chosen.tf_static.end());
  if (!chosen.odom.empty()) topics.push_back(chosen.odom);
  if (!chosen.imu.empty()) topics.push_back(chosen.imu);
  if (topics.empty()) return;
  const RosReadStats stats = source.Read(topics, salvage, [&](const RosBagMessage& m) {
    if (const auto* tf = std::get_if<RosTfMessage>(&m.message)) {
      const bool is_static =
          std::find(chosen.tf_static.begin(), chosen.tf_static.end(), m.topic) !=
          chosen.tf_static.end();
      for (const RosTransformStamped& t : tf->transforms) {
        context->tf.Add(t, is_static, MessageTime(t.header, m.record_time, nullptr));
      }
    } else if (const auto* odom = std::get_if<RosOdometry>(&m.message)) {
      const double t = MessageTime(odom->header, m.record_time, nullptr);
      context->odometry.emplace_back(t, *odom);
      context->SeeTime(t);
    } else if (const auto* imu = std::get_if<RosImu>(&m.message)) {
      const double t = MessageTime(imu->header, m.record_time, nullptr);
      context->imu.emplace_back(t, *imu);
      context->SeeTime(t);
    }
    return true;
  });
  result->dropped_messages += stats.dropped;
  if (result->first_drop.empty()) result->first_drop = stats.first_drop;
  // By their own stamps (the bag is in record order): poses and IMU samples go forward in time.
  auto by_time = [](const auto& a, const auto& b) { return a.first < b.first; };
  std::stable_sort(context->odometry.begin(), context->odometry.end(), by_time);
  std::stable_sort(context->imu.begin(), context->imu.end(), by_time);
}

// The first message of each sensor topic: its frame, fields and time.
void ReadFirstSensorMessages(RosBagSource& source, const RosTopicChoice& chosen, bool salvage,
                             BagContext* context) {
  std::vector<std::string> topics;
  if (!chosen.radar.empty()) topics.push_back(chosen.radar);
  if (!chosen.lidar.empty()) topics.push_back(chosen.lidar);
  bool radar_seen = chosen.radar.empty(), lidar_seen = chosen.lidar.empty();
  source.Read(topics, salvage, [&](const RosBagMessage& m) {
    const bool is_radar = m.topic == chosen.radar;
    if ((is_radar && radar_seen) || (!is_radar && lidar_seen)) return !(radar_seen && lidar_seen);
    const RosHeader* header = nullptr;
    if (const auto* cloud = std::get_if<RosPointCloud2>(&m.message)) {
      header = &cloud->header;
      (is_radar ? context->radar_fields : context->lidar_fields) = FindCloudFields(*cloud);
    } else if (const auto* scan = std::get_if<RosLaserScan>(&m.message)) {
      header = &scan->header;
    }
    if (header != nullptr) {
      (is_radar ? context->radar_frame : context->lidar_frame) = StripFrameSlash(header->frame_id);
      (is_radar ? radar_seen : lidar_seen) = true;
      context->SeeTime(MessageTime(*header, m.record_time, nullptr));
    }
    return !(radar_seen && lidar_seen);
  });
}

std::string ChooseBodyFrame(const RosImportOptions& options, const BagContext& context) {
  if (!options.base_frame.empty()) return StripFrameSlash(options.base_frame);
  if (!context.odometry.empty() && !context.odometry.front().second.child_frame_id.empty()) {
    return StripFrameSlash(context.odometry.front().second.child_frame_id);
  }
  // base_link (REP-105's body frame, the --help default) wherever the bag names it: in tf, or
  // as the frame of a sensor or of the IMU (a bag with neither tf nor odometry).
  bool names_base_link = context.tf.HasFrame("base_link") ||
                         context.radar_frame == "base_link" || context.lidar_frame == "base_link";
  for (const auto& sample : context.imu) {
    const std::string frame = StripFrameSlash(sample.second.header.frame_id);
    names_base_link = names_base_link || frame == "base_link";
  }
  if (names_base_link) return "base_link";
  if (!context.radar_frame.empty()) return context.radar_frame;
  if (!context.lidar_frame.empty()) return context.lidar_frame;
  if (context.imu.empty()) return "";
  return StripFrameSlash(context.imu.front().second.header.frame_id);
}

// body <- frame, identity for the body itself or an unnamed frame.
Eigen::Isometry3d Extrinsic(const BagContext& context, const std::string& body,
                            const std::string& frame, const char* what, const std::string& file) {
  if (frame.empty() || frame == body) return Eigen::Isometry3d::Identity();
  const double t = context.first_time.value_or(0);
  const std::optional<Eigen::Isometry3d> transform = context.tf.Lookup(body, frame, t);
  if (!transform) {
    std::string frames;
    for (const std::string& f : context.tf.Frames()) frames += (frames.empty() ? "" : ", ") + f;
    ThrowInputError(file, std::string("no transform from the ") + what + " frame '" + frame +
                              "' to the body frame '" + body + "' in /tf or /tf_static (frames: " +
                              (frames.empty() ? "none" : frames) + "); name the body with "
                              "--base-frame");
  }
  return *transform;
}

std::vector<FieldSpec> RadarLayout(const CloudFieldsPresent& present,
                                   const RadarCloudOptions& options) {
  std::vector<FieldSpec> fields(RadarFields().begin(), RadarFields().begin() + 3);
  if (present.velocity) fields.push_back(RadarFields()[3]);
  if (present.intensity && options.intensity_is_snr_db) fields.push_back(RadarFields()[4]);
  return fields;
}

std::vector<FieldSpec> LidarLayout(const CloudFieldsPresent& present) {
  std::vector<FieldSpec> fields(LidarFields().begin(), LidarFields().begin() + 3);
  if (present.intensity) fields.push_back(LidarFields()[3]);
  if (present.ring) fields.push_back(LidarFields()[4]);
  return fields;
}

// Poses of the body in the odometry's fixed frame (composed with child <- body when the
// odometry's child frame is not the body).
void AddOdometryPoses(const BagContext& context, const std::string& body, double t0,
                      const std::string& file, RecordingWriter* writer) {
  for (const auto& [t, odom] : context.odometry) {
    const std::string child = StripFrameSlash(odom.child_frame_id);
    const Eigen::Isometry3d child_from_body = Extrinsic(context, child, body, "body", file);
    writer->AddOdomPose(ToPose(t - t0, ToIsometry(odom.pose) * child_from_body));
  }
}

// Poses from the tf chain odom <- body, one per sample of its dynamic edges.
bool AddTfPoses(const BagContext& context, const std::string& body, double t0,
                RecordingWriter* writer) {
  if (!context.tf.HasFrame("odom") || body == "odom") return false;
  const std::vector<double> times = context.tf.DynamicTimes("odom", body);
  for (double t : times) {
    writer->AddOdomPose(ToPose(t - t0, *context.tf.Lookup("odom", body, t)));
  }
  return !times.empty();
}

void AddImuSamples(const BagContext& context, const std::string& body, double t0,
                   const std::string& file, RecordingWriter* writer) {
  for (const auto& [t, imu] : context.imu) {
    const Eigen::Matrix3d r =
        Extrinsic(context, body, StripFrameSlash(imu.header.frame_id), "IMU", file).linear();
    const Eigen::Vector3d w = r * Eigen::Vector3d(imu.angular_velocity.data());
    const Eigen::Vector3d a = r * Eigen::Vector3d(imu.linear_acceleration.data());
    writer->AddImuSample(ImuSample{t - t0, w.x(), w.y(), w.z(), a.x(), a.y(), a.z()});
  }
}

// A sensor stream of the header: its topic, rate, extrinsic (body <- frame) and fields.
StreamInfo SensorStream(const std::string& topic, const char* what, const std::string& frame,
                        std::vector<FieldSpec> fields, const BagContext& context,
                        const RosImportResult& result, const std::string& file) {
  StreamInfo s;
  s.present = true;
  s.sensor = std::string(what) + " on " + topic;
  s.rate_hz = RateHz(result.topics, topic);
  s.extrinsic =
      SensorExtrinsic::FromIsometry(Extrinsic(context, result.body_frame, frame, what, file));
  s.fields = std::move(fields);
  return s;
}

// The frames of the sensor topics, timed from `t0`, into `writer`.
void WriteSensorFrames(RosBagSource& source, const RosImportOptions& options, double t0,
                       RecordingWriter* writer, RosImportResult* result) {
  const RosTopicChoice& chosen = result->chosen;
  std::vector<std::string> topics;
  for (const std::string* t : {&chosen.radar, &chosen.lidar}) {
    if (!t->empty()) topics.push_back(*t);
  }
  double last_radar = -std::numeric_limits<double>::infinity(), last_lidar = last_radar;
  // False (and counted) for a frame whose time goes back on its stream.
  auto in_order = [&](double t, double* last) {
    if (t < *last) {
      ++result->out_of_order_frames;
      return false;
    }
    *last = t;
    return true;
  };
  uint64_t index = 0;
  const RosReadStats stats = source.Read(topics, options.salvage, [&](const RosBagMessage& m) {
    const std::string where =
        source.path() + ": " + m.topic + " message " + std::to_string(index++);
    const bool is_radar = m.topic == chosen.radar;
    bool record_time = false;
    try {
      if (const auto* cloud = std::get_if<RosPointCloud2>(&m.message)) {
        const double t = MessageTime(cloud->header, m.record_time, &record_time) - t0;
        if (!in_order(t, is_radar ? &last_radar : &last_lidar)) return true;
        if (is_radar) {
          writer->WriteRadar({t, RadarPointsFromCloud(*cloud, options.radar, where)});
        } else {
          writer->WriteLidar({t, LidarPointsFromCloud(*cloud, options.lidar, where)});
        }
      } else if (const auto* scan = std::get_if<RosLaserScan>(&m.message)) {
        const double t = MessageTime(scan->header, m.record_time, &record_time) - t0;
        if (!in_order(t, &last_lidar)) return true;
        writer->WriteLidar({t, LidarPointsFromScan(*scan, where)});
      }
    } catch (const InputError& e) {
      if (!options.salvage) throw;
      if (result->first_drop.empty()) result->first_drop = e.what();
      ++result->dropped_messages;
      return true;
    }
    if (record_time) ++result->record_time_frames;
    return true;
  });
  result->dropped_messages += stats.dropped;
  if (result->first_drop.empty()) result->first_drop = stats.first_drop;
}

}  // namespace

bool RosImportOptions::IsValid(std::string* error) const { return lidar.IsValid(error); }

RosImportResult ImportRosBag(RosBagSource& source, const RosImportOptions& options,
                             const std::string& out_dir) {
  std::string error;
  RequireInput(options.IsValid(&error), "ros import", error);
  const std::string& file = source.path();
  RosImportResult result;
  result.topics = source.Topics();
  result.chosen = ChooseRosTopics(result.topics, options.topics, file);
  const RosTopicChoice& chosen = result.chosen;

  BagContext context;
  ReadTransformsOdometryImu(source, chosen, options.salvage, &context, &result);
  ReadFirstSensorMessages(source, chosen, options.salvage, &context);
  result.body_frame = ChooseBodyFrame(options, context);
  const double t0 = context.first_time.value_or(0);

  RecordingHeader header;
  header.source = source.kind() + " import " + file;
  header.scene = "";  // a real run has no scene file: `source` names the capture
  header.mode = "recorded";
  if (!chosen.radar.empty()) {
    header.radar = SensorStream(chosen.radar, "radar", context.radar_frame,
                                RadarLayout(context.radar_fields, options.radar), context, result,
                                file);
    result.radar_has_velocity = context.radar_fields.velocity;
  }
  if (!chosen.lidar.empty()) {
    header.lidar = SensorStream(chosen.lidar, "lidar", context.lidar_frame,
                                LidarLayout(context.lidar_fields), context, result, file);
  }
  RecordingWriter writer(out_dir, header, RecordingWriterOptions{});
  WriteSensorFrames(source, options, t0, &writer, &result);
  RequireInput(writer.header().radar.frames + writer.header().lidar.frames > 0, file,
               "no radar or lidar frame could be read");
  if (!context.odometry.empty()) {
    AddOdometryPoses(context, result.body_frame, t0, file, &writer);
  } else {
    result.odom_from_tf = AddTfPoses(context, result.body_frame, t0, &writer);
  }
  AddImuSamples(context, result.body_frame, t0, file, &writer);
  writer.Finish();
  result.header = writer.header();
  return result;
}

}  // namespace millimap
