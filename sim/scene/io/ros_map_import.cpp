#include "sim/scene/io/ros_map_import.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <functional>

#include "sim/core/error.h"
#include "sim/scene/io/skeleton.h"
#include "sim/scene/model/polygon2d.h"

namespace millimap {

bool RosMapImportOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (construction.empty()) return fail("construction: must name a construction");
  if (!(wall_height > 0)) return fail("wall_height: must be > 0 m");
  if (!(min_blob_area >= 0)) return fail("min_blob_area: must be >= 0 m^2");
  if (!(bridge_gap >= 0)) return fail("bridge_gap: must be >= 0 m");
  if (!(simplify_tolerance >= 0)) return fail("simplify_tolerance: must be >= 0 pixels");
  if (!(min_thickness >= 0)) return fail("min_thickness: must be >= 0 m");
  return true;
}

namespace {

// Occupied cells of blobs of at least `min_pixels` pixels (8-connected).
cv::Mat OccupiedWithoutSpeckle(const RosMap& map, int min_pixels, RosMapImportStats* stats) {
  cv::Mat occupied = cv::Mat::zeros(map.image.size(), CV_8U);
  for (int r = 0; r < map.height(); ++r) {
    for (int c = 0; c < map.width(); ++c) {
      if (map.Cell(c, r) == CellState::kOccupied) occupied.at<uint8_t>(r, c) = 1;
    }
  }
  cv::Mat labels, blob_stats, centroids;
  const int n =
      cv::connectedComponentsWithStats(occupied, labels, blob_stats, centroids, 8, CV_32S);
  std::vector<uint8_t> keep(n, 0);
  for (int i = 1; i < n; ++i) {
    keep[i] = blob_stats.at<int>(i, cv::CC_STAT_AREA) >= min_pixels;
    (keep[i] ? stats->blobs_kept : stats->blobs_dropped)++;
  }
  for (int r = 0; r < occupied.rows; ++r) {
    for (int c = 0; c < occupied.cols; ++c) occupied.at<uint8_t>(r, c) = keep[labels.at<int>(r, c)];
  }
  return occupied;
}

}  // namespace

FloorPlan ImportRosMap(const RosMap& map, const RosMapImportOptions& options,
                       RosMapImportStats* stats) {
  std::string error;
  if (!options.IsValid(&error)) ThrowInputError("ROS map import options", error);
  RequireInput(!map.image.empty() && map.image.type() == CV_8UC1, map.ToString(),
               "expected a non-empty 8-bit single-channel image");
  RosMapImportStats local;
  RosMapImportStats* st = stats != nullptr ? stats : &local;
  *st = RosMapImportStats{};
  const double res = map.resolution;
  const int min_pixels = static_cast<int>(std::ceil(options.min_blob_area / (res * res) - 1e-9));
  cv::Mat occupied = OccupiedWithoutSpeckle(map, std::max(1, min_pixels), st);
  const int bridge = static_cast<int>(std::round(options.bridge_gap / res));
  if (bridge > 0) {
    // Closing with a square of odd side 2 ceil(g / 2) + 1 (odd, so it is centred and shifts
    // nothing) joins cells up to g empty pixels apart.
    const int side = 2 * ((bridge + 1) / 2) + 1;
    cv::morphologyEx(occupied, occupied, cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_RECT, cv::Size(side, side)));
  }

  // Distance of each occupied pixel's centre to the nearest free pixel's centre, in pixels:
  // a wall k pixels wide has about (k + 1) / 2 at its centre line, so width = 2 d - 1.
  cv::Mat padded, distance;
  cv::copyMakeBorder(occupied, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::distanceTransform(padded, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  distance = distance(cv::Rect(1, 1, occupied.cols, occupied.rows));
  auto width_px = [&](const std::vector<cv::Point>& pixels) {
    double sum = 0;
    for (const cv::Point& p : pixels) sum += distance.at<float>(p);
    return std::max(1.0, 2 * sum / static_cast<double>(pixels.size()) - 1);
  };

  FloorPlan plan;
  plan.name = options.name;
  plan.ceiling_height = options.wall_height;
  auto to_world = [&](const cv::Point& p) { return map.PixelCenter(p.x, p.y); };
  std::function<void(const std::vector<Eigen::Vector2d>&, double)> add_wall =
      [&](const std::vector<Eigen::Vector2d>& polyline, double thickness) {
        // A simplified chain may cross itself (or end where it starts): split it in two.
        if (polyline.size() > 2 && FindSelfIntersection(polyline, false)[0] >= 0) {
          ++st->chains_split;
          const size_t mid = polyline.size() / 2;
          add_wall({polyline.begin(), polyline.begin() + static_cast<long>(mid) + 1}, thickness);
          add_wall({polyline.begin() + static_cast<long>(mid), polyline.end()}, thickness);
          return;
        }
        Wall w;
        w.id = "w" + std::to_string(plan.walls.size());
        w.polyline = polyline;
        w.thickness = thickness;
        w.height = options.wall_height;
        w.construction = options.construction;
        plan.walls.push_back(std::move(w));
      };
  auto add_square = [&](const cv::Point& pixel, double side) {
    FloorObject o;
    o.id = "b" + std::to_string(plan.objects.size());
    o.kind = ObjectKind::kBox;
    const Eigen::Vector2d c = to_world(pixel);
    const double h = side / 2;
    o.footprint = {c + Eigen::Vector2d(-h, -h), c + Eigen::Vector2d(h, -h),
                   c + Eigen::Vector2d(h, h), c + Eigen::Vector2d(-h, h)};
    o.height = options.wall_height;
    o.construction = options.construction;
    plan.objects.push_back(std::move(o));
  };

  const cv::Mat skeleton = ThinZhangSuen(occupied);
  for (const PixelChain& chain : TraceSkeleton(skeleton)) {
    const double thickness = std::max(options.min_thickness, width_px(chain.pixels) * res);
    if (chain.pixels.size() == 1) {
      add_square(chain.pixels[0], thickness);
      continue;
    }
    std::vector<cv::Point> simple;
    cv::approxPolyDP(chain.pixels, simple, options.simplify_tolerance, chain.closed);
    std::vector<Eigen::Vector2d> polyline;
    for (const cv::Point& p : simple) polyline.push_back(to_world(p));
    if (chain.closed && polyline.size() >= 3 && FindSelfIntersection(polyline, true)[0] < 0) {
      add_wall(polyline, thickness);
      plan.walls.back().closed = true;
      continue;
    }
    if (chain.closed) polyline.push_back(polyline.front());  // open the loop at its first vertex
    if (polyline.size() < 2 || (polyline.size() == 2 && polyline[0] == polyline[1])) {
      add_square(chain.pixels[0], thickness);
      continue;
    }
    add_wall(polyline, thickness);
  }
  st->walls = static_cast<int>(plan.walls.size());
  st->objects = static_cast<int>(plan.objects.size());
  return plan;
}

}  // namespace millimap
