#include "mapping/box_room.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace millimap::mapping {

std::string BoxRoom::ToString() const {
  std::ostringstream s;
  s << "BoxRoom{x [" << min_x << ", " << max_x << "], y [" << min_y << ", " << max_y << "] m}";
  return s.str();
}

double BoxRoomRange(const BoxRoom& room, const Eigen::Vector2d& origin, double angle) {
  // Ray o + t d against the slabs: the first face hit from inside is at the smallest positive
  // t among (face - o) / d over the faces the ray heads towards.
  const double dx = std::cos(angle);
  const double dy = std::sin(angle);
  double t = std::numeric_limits<double>::infinity();
  if (dx > 0) t = std::min(t, (room.max_x - origin.x()) / dx);
  if (dx < 0) t = std::min(t, (room.min_x - origin.x()) / dx);
  if (dy > 0) t = std::min(t, (room.max_y - origin.y()) / dy);
  if (dy < 0) t = std::min(t, (room.min_y - origin.y()) / dy);
  return t;
}

Scan SimulateBoxRoomScan(const BoxRoom& room, const Eigen::Isometry3d& sensor_pose, int rays,
                         double max_range) {
  Scan scan;
  scan.sensor_pose = sensor_pose;
  scan.points.reserve(rays);
  scan.max_range.reserve(rays);
  const Eigen::Vector2d origin = sensor_pose.translation().head<2>();
  const Eigen::Matrix3d rotation = sensor_pose.linear();
  const double yaw = std::atan2(rotation(1, 0), rotation(0, 0));
  for (int i = 0; i < rays; ++i) {
    const double local_angle = 2.0 * M_PI * i / rays;
    const double range = BoxRoomRange(room, origin, yaw + local_angle);
    const double reported = std::min(range, max_range);
    scan.points.emplace_back(static_cast<float>(reported * std::cos(local_angle)),
                             static_cast<float>(reported * std::sin(local_angle)), 0.0f);
    scan.max_range.push_back(range > max_range ? 1 : 0);
  }
  return scan;
}

std::vector<Eigen::Isometry3d> BoxRoomLoop(const BoxRoom& room, int count, double inset,
                                           double z) {
  const double x0 = room.min_x + inset, x1 = room.max_x - inset;
  const double y0 = room.min_y + inset, y1 = room.max_y - inset;
  const double w = x1 - x0, h = y1 - y0;
  const double perimeter = 2 * (w + h);
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < count; ++i) {
    double s = perimeter * i / count;  // arc length along the loop, counter-clockwise
    if (s < w) {
      poses.push_back(PlanarPose(x0 + s, y0, 0.0, z));
    } else if ((s -= w) < h) {
      poses.push_back(PlanarPose(x1, y0 + s, M_PI / 2, z));
    } else if ((s -= h) < w) {
      poses.push_back(PlanarPose(x1 - s, y1, M_PI, z));
    } else {
      s -= w;
      poses.push_back(PlanarPose(x0, y1 - s, -M_PI / 2, z));
    }
  }
  return poses;
}

RosMap BoxRoomRaster(const BoxRoom& room, double resolution, int margin) {
  // Cell index of each face (the cell whose span contains the face coordinate).
  const int face_x0 = static_cast<int>(std::floor(room.min_x / resolution));
  const int face_x1 = static_cast<int>(std::floor(room.max_x / resolution));
  const int face_y0 = static_cast<int>(std::floor(room.min_y / resolution));
  const int face_y1 = static_cast<int>(std::floor(room.max_y / resolution));
  const int min_x = face_x0 - margin, max_x = face_x1 + margin;
  const int min_y = face_y0 - margin, max_y = face_y1 + margin;
  RosMap map;
  map.resolution = resolution;
  map.origin = {min_x * resolution, min_y * resolution, 0.0};
  map.image = cv::Mat(max_y - min_y + 1, max_x - min_x + 1, CV_8UC1, cv::Scalar(kUnknownPixel));
  for (int y = min_y; y <= max_y; ++y) {
    for (int x = min_x; x <= max_x; ++x) {
      const bool within_x = x >= face_x0 && x <= face_x1;
      const bool within_y = y >= face_y0 && y <= face_y1;
      CellState state = CellState::kUnknown;
      if (within_x && within_y) {
        const bool on_face = x == face_x0 || x == face_x1 || y == face_y0 || y == face_y1;
        state = on_face ? CellState::kOccupied : CellState::kFree;
      }
      map.image.at<uint8_t>(max_y - y, x - min_x) = PixelFor(state);
    }
  }
  return map;
}

}  // namespace millimap::mapping
