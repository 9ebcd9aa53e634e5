#include "sim/recording/import/point_cloud2.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "sim/core/error.h"

namespace millimap {
namespace {

int DatatypeSize(uint8_t datatype) {
  switch (datatype) {
    case 1: case 2: return 1;  // INT8, UINT8
    case 3: case 4: return 2;  // INT16, UINT16
    case 5: case 6: case 7: return 4;  // INT32, UINT32, FLOAT32
    case 8: return 8;  // FLOAT64
    default: return 0;
  }
}

// Reads `size` bytes at `p` as an unsigned integer of the cloud's byte order.
uint64_t RawValue(const unsigned char* p, int size, bool big_endian) {
  uint64_t v = 0;
  for (int i = 0; i < size; ++i) {
    const int shift = 8 * (big_endian ? size - 1 - i : i);
    v |= static_cast<uint64_t>(p[i]) << shift;
  }
  return v;
}

double FieldValue(const unsigned char* point, const RosPointField& field, bool big_endian) {
  const int size = DatatypeSize(field.datatype);
  const uint64_t raw = RawValue(point + field.offset, size, big_endian);
  switch (field.datatype) {
    case 1: return static_cast<int8_t>(raw);
    case 2: return static_cast<uint8_t>(raw);
    case 3: return static_cast<int16_t>(raw);
    case 4: return static_cast<uint16_t>(raw);
    case 5: return static_cast<int32_t>(raw);
    case 6: return static_cast<uint32_t>(raw);
    case 7: {
      const uint32_t bits = static_cast<uint32_t>(raw);
      float f;
      std::memcpy(&f, &bits, 4);
      return f;
    }
    default: {
      double d;
      std::memcpy(&d, &raw, 8);
      return d;
    }
  }
}

const RosPointField* FindField(const RosPointCloud2& cloud, const char* name) {
  for (const RosPointField& f : cloud.fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

// Checks the cloud's sizes and fields, then calls `visit(point bytes)` for each point.
template <typename Visit>
void ForEachPoint(const RosPointCloud2& cloud, const std::string& where, Visit&& visit) {
  for (const RosPointField& f : cloud.fields) {
    const int size = DatatypeSize(f.datatype);
    RequireInput(size > 0, where,
                 "field '" + f.name + "' has datatype " + std::to_string(f.datatype) +
                     ", expected 1..8 (sensor_msgs/PointField)");
    RequireInput(static_cast<uint64_t>(f.offset) + size <= cloud.point_step, where,
                 "field '" + f.name + "' at offset " + std::to_string(f.offset) +
                     " does not fit the point_step of " + std::to_string(cloud.point_step));
  }
  RequireInput(static_cast<uint64_t>(cloud.point_step) * cloud.width <= cloud.row_step, where,
               "row_step " + std::to_string(cloud.row_step) + " is shorter than width " +
                   std::to_string(cloud.width) + " x point_step " +
                   std::to_string(cloud.point_step));
  const uint64_t expected = static_cast<uint64_t>(cloud.row_step) * cloud.height;
  RequireInput(cloud.data.size() >= expected, where,
               "data holds " + std::to_string(cloud.data.size()) + " bytes, expected height x " +
                   "row_step = " + std::to_string(expected));
  const auto* data = reinterpret_cast<const unsigned char*>(cloud.data.data());
  for (uint32_t row = 0; row < cloud.height; ++row) {
    for (uint32_t col = 0; col < cloud.width; ++col) {
      visit(data + static_cast<uint64_t>(row) * cloud.row_step +
            static_cast<uint64_t>(col) * cloud.point_step);
    }
  }
}

struct XyzFields {
  const RosPointField *x, *y, *z;
};

XyzFields RequireXyz(const RosPointCloud2& cloud, const std::string& where) {
  XyzFields xyz{FindField(cloud, "x"), FindField(cloud, "y"), FindField(cloud, "z")};
  std::string names;
  for (const RosPointField& f : cloud.fields) names += (names.empty() ? "" : ", ") + f.name;
  RequireInput(xyz.x && xyz.y && xyz.z, where,
               "point cloud without x, y and z fields (it has: " +
                   (names.empty() ? std::string("none") : names) + ")");
  return xyz;
}

// The point's x, y, z; false when one is not finite (a missing return).
template <typename Point>
bool ReadXyz(const unsigned char* p, const XyzFields& xyz, bool big_endian, Point* point) {
  point->x = static_cast<float>(FieldValue(p, *xyz.x, big_endian));
  point->y = static_cast<float>(FieldValue(p, *xyz.y, big_endian));
  point->z = static_cast<float>(FieldValue(p, *xyz.z, big_endian));
  return std::isfinite(point->x) && std::isfinite(point->y) && std::isfinite(point->z);
}

}  // namespace

CloudFieldsPresent FindCloudFields(const RosPointCloud2& cloud) {
  return {FindField(cloud, "velocity") != nullptr, FindField(cloud, "intensity") != nullptr,
          FindField(cloud, "ring") != nullptr};
}

bool LidarCloudOptions::IsValid(std::string* error) const {
  if (!(intensity_scale > 0) || !std::isfinite(intensity_scale)) {
    if (error) *error = "key 'intensity_scale': expected a finite number > 0";
    return false;
  }
  return true;
}

std::vector<RadarPoint> RadarPointsFromCloud(const RosPointCloud2& cloud,
                                             const RadarCloudOptions& options,
                                             const std::string& where) {
  const XyzFields xyz = RequireXyz(cloud, where);
  const RosPointField* velocity = FindField(cloud, "velocity");
  const RosPointField* snr = options.intensity_is_snr_db ? FindField(cloud, "intensity") : nullptr;
  const bool be = cloud.is_bigendian;
  std::vector<RadarPoint> points;
  ForEachPoint(cloud, where, [&](const unsigned char* p) {
    RadarPoint point;
    if (!ReadXyz(p, xyz, be, &point)) return;
    if (velocity) point.velocity = static_cast<float>(FieldValue(p, *velocity, be));
    if (snr) point.snr_db = static_cast<float>(FieldValue(p, *snr, be));
    points.push_back(point);
  });
  return points;
}

std::vector<LidarPoint> LidarPointsFromCloud(const RosPointCloud2& cloud,
                                             const LidarCloudOptions& options,
                                             const std::string& where) {
  const XyzFields xyz = RequireXyz(cloud, where);
  const RosPointField* intensity = FindField(cloud, "intensity");
  const RosPointField* ring = FindField(cloud, "ring");
  const bool be = cloud.is_bigendian;
  std::vector<LidarPoint> points;
  ForEachPoint(cloud, where, [&](const unsigned char* p) {
    LidarPoint point;
    if (!ReadXyz(p, xyz, be, &point)) return;
    if (intensity) {
      const double v = FieldValue(p, *intensity, be) * options.intensity_scale;
      point.intensity = static_cast<float>(std::isfinite(v) ? std::clamp(v, 0.0, 1.0) : 0.0);
    }
    if (ring) {
      const double r = FieldValue(p, *ring, be);
      point.ring = r >= 0 && r < (1 << 24) ? static_cast<int>(r) : -1;
    }
    points.push_back(point);
  });
  return points;
}

std::vector<LidarPoint> LidarPointsFromScan(const RosLaserScan& scan, const std::string& where) {
  RequireInput(std::isfinite(scan.angle_min) && std::isfinite(scan.angle_increment), where,
               "laser scan with a non-finite angle_min or angle_increment");
  std::vector<LidarPoint> points;
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const double r = scan.ranges[i];
    if (!std::isfinite(r) || r < scan.range_min || r > scan.range_max) continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    LidarPoint p;
    p.x = static_cast<float>(r * std::cos(a));
    p.y = static_cast<float>(r * std::sin(a));
    points.push_back(p);
  }
  return points;
}

}  // namespace millimap
