#include "mapping/dataset/run_agreement.h"

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "mapping/recording_mapper.h"
#include "mapping/visible_truth.h"
#include "sim/core/error.h"

namespace millimap::mapping {
namespace {

double Heading(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d forward = pose.linear() * Eigen::Vector3d::UnitX();
  return std::atan2(forward.y(), forward.x());
}

double Degrees(double rad) { return rad * 180.0 / M_PI; }

// The map_saver pixels of `pixels` read as cell states (0 occupied, 254 free, 205 unknown).
cv::Mat StatesOfPixels(const cv::Mat& pixels) {
  cv::Mat states(pixels.size(), CV_8UC1);
  for (int r = 0; r < pixels.rows; ++r) {
    for (int c = 0; c < pixels.cols; ++c) {
      states.at<uint8_t>(r, c) = static_cast<uint8_t>(ClassifyPixel(pixels.at<uint8_t>(r, c)));
    }
  }
  return states;
}

}  // namespace

std::string OdometryDrift::ToString() const {
  if (!measured) return "no odometry";
  std::ostringstream s;
  s.precision(3);
  s << "max " << max_position_m << " m, " << Degrees(max_heading_rad) << " deg; end "
    << end_position_m << " m, " << Degrees(end_heading_rad) << " deg";
  return s.str();
}

OdometryDrift MeasureOdometryDrift(const std::vector<PoseStamped>& truth,
                                   const std::vector<PoseStamped>& odom) {
  OdometryDrift drift;
  for (const PoseStamped& o : odom) {
    Eigen::Isometry3d true_pose;
    if (!InterpolatePose(truth, o.t, 0.0, &true_pose)) continue;
    Eigen::Isometry3d odom_pose = Eigen::Isometry3d::Identity();
    odom_pose.translation() = Eigen::Vector3d(o.x, o.y, o.z);
    odom_pose.linear() = Eigen::Quaterniond(o.qw, o.qx, o.qy, o.qz).normalized().toRotationMatrix();
    const double position = (odom_pose.translation() - true_pose.translation()).head<2>().norm();
    const double heading =
        std::abs(std::remainder(Heading(odom_pose) - Heading(true_pose), 2 * M_PI));
    drift.measured = true;
    drift.max_position_m = std::max(drift.max_position_m, position);
    drift.max_heading_rad = std::max(drift.max_heading_rad, heading);
    drift.end_position_m = position;
    drift.end_heading_rad = heading;
  }
  return drift;
}

bool DriftTolerance::IsValid(std::string* error) const {
  if (!(position_m > 0) || !(heading_deg > 0)) {
    if (error) *error = "--max-drift, --max-drift-deg: expected tolerances > 0 (m, deg)";
    return false;
  }
  return true;
}

bool DriftExceeds(const OdometryDrift& drift, const DriftTolerance& tolerance) {
  return drift.measured && (drift.max_position_m > tolerance.position_m ||
                            Degrees(drift.max_heading_rad) > tolerance.heading_deg);
}

MapMetrics LidarAgreement(const cv::Mat& lidar_pixels, const cv::Mat& truth_pixels,
                          double resolution) {
  RequireInput(lidar_pixels.size() == truth_pixels.size(), "LidarAgreement",
               "expected the lidar map and the truth on one grid");
  return CompareStates(StatesOfPixels(lidar_pixels),
                       VisibleSurfaceStates(StatesOfPixels(truth_pixels)), resolution);
}

}  // namespace millimap::mapping
