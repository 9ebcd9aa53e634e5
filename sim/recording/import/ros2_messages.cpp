#include "sim/recording/import/ros2_messages.h"

#include "sim/recording/import/cdr_reader.h"

namespace millimap {
namespace {

// builtin_interfaces/Time {int32 sec, uint32 nanosec} and std_msgs/Header.
RosHeader ReadHeader(CdrReader& r) {
  RosHeader h;
  const int32_t sec = r.I32();
  const uint32_t nanosec = r.U32();
  h.stamp = sec + nanosec * 1e-9;
  h.frame_id = r.String();
  return h;
}

std::array<double, 3> ReadVector3(CdrReader& r) {
  std::array<double, 3> v;
  for (double& x : v) x = r.F64();
  return v;
}

std::array<double, 4> ReadQuaternion(CdrReader& r) {
  std::array<double, 4> q;
  for (double& x : q) x = r.F64();
  return q;
}

void SkipF64(CdrReader& r, int n) {
  for (int i = 0; i < n; ++i) r.F64();
}

RosPointCloud2 ReadPointCloud2(CdrReader& r) {
  RosPointCloud2 m;
  m.header = ReadHeader(r);
  m.height = r.U32();
  m.width = r.U32();
  const uint32_t n = r.SequenceLength(13);  // a PointField takes at least 13 bytes
  for (uint32_t i = 0; i < n; ++i) {
    RosPointField f;
    f.name = r.String();
    f.offset = r.U32();
    f.datatype = r.U8();
    f.count = r.U32();
    m.fields.push_back(f);
  }
  m.is_bigendian = r.Bool();
  m.point_step = r.U32();
  m.row_step = r.U32();
  m.data = r.U8Sequence();
  r.Bool();  // is_dense
  return m;
}

RosLaserScan ReadLaserScan(CdrReader& r) {
  RosLaserScan m;
  m.header = ReadHeader(r);
  m.angle_min = r.F32();
  m.angle_max = r.F32();
  m.angle_increment = r.F32();
  m.time_increment = r.F32();
  m.scan_time = r.F32();
  m.range_min = r.F32();
  m.range_max = r.F32();
  m.ranges = r.F32Sequence();
  m.intensities = r.F32Sequence();
  return m;
}

RosTransform ReadPose(CdrReader& r) {
  RosTransform t;
  t.translation = ReadVector3(r);
  t.rotation = ReadQuaternion(r);
  return t;
}

RosOdometry ReadOdometry(CdrReader& r) {
  RosOdometry m;
  m.header = ReadHeader(r);
  m.child_frame_id = r.String();
  m.pose = ReadPose(r);  // PoseWithCovariance.pose
  SkipF64(r, 36);        // its covariance
  m.linear_velocity = ReadVector3(r);
  m.angular_velocity = ReadVector3(r);
  SkipF64(r, 36);
  return m;
}

RosImu ReadImu(CdrReader& r) {
  RosImu m;
  m.header = ReadHeader(r);
  m.orientation = ReadQuaternion(r);
  SkipF64(r, 9);
  m.angular_velocity = ReadVector3(r);
  SkipF64(r, 9);
  m.linear_acceleration = ReadVector3(r);
  SkipF64(r, 9);
  return m;
}

RosTfMessage ReadTf(CdrReader& r) {
  RosTfMessage m;
  const uint32_t n = r.SequenceLength(8 + 4 + 4 + 56);  // the least a TransformStamped takes
  for (uint32_t i = 0; i < n; ++i) {
    RosTransformStamped t;
    t.header = ReadHeader(r);
    t.child_frame_id = r.String();
    t.transform = ReadPose(r);  // Transform: Vector3 translation, Quaternion rotation
    m.transforms.push_back(t);
  }
  return m;
}

}  // namespace

std::optional<RosMessage> DecodeRos2Message(const std::string& type, const std::string& data,
                                            const std::string& where) {
  if (!IsReadableRosType(type)) return std::nullopt;
  CdrReader r(data, where);
  if (type == kPointCloud2Type) return ReadPointCloud2(r);
  if (type == kLaserScanType) return ReadLaserScan(r);
  if (type == kOdometryType) return ReadOdometry(r);
  if (type == kImuType) return ReadImu(r);
  return ReadTf(r);
}

}  // namespace millimap
