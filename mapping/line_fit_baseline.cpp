#include "mapping/line_fit_baseline.h"

#include <opencv2/imgproc.hpp>

#include <cmath>

#include "mapping/map_alignment.h"
#include "sim/core/error.h"

namespace millimap::mapping {

bool LineFitOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (!(rho_px > 0)) return fail("rho_px: expected a positive number of pixels");
  if (!(theta_rad > 0 && theta_rad < M_PI)) return fail("theta_rad: expected in (0, pi)");
  if (votes < 1) return fail("votes: expected at least 1");
  if (!(min_length_m >= 0)) return fail("min_length_m: expected 0 or more metres");
  if (!(max_gap_m >= 0)) return fail("max_gap_m: expected 0 or more metres");
  if (thickness_px < 1) return fail("thickness_px: expected at least 1 pixel");
  return true;
}

cv::Mat FitLineStates(const cv::Mat& radar_states, double resolution, const LineFitOptions& options,
                      std::vector<cv::Vec4i>* lines) {
  std::string error;
  RequireInput(options.IsValid(&error), "line fit options", error);
  RequireInput(radar_states.type() == CV_8UC1 && resolution > 0, "FitLineStates",
               "expected a CV_8UC1 state raster and a positive resolution");
  const cv::Mat occupied = radar_states == static_cast<uint8_t>(CellState::kOccupied);
  std::vector<cv::Vec4i> segments;
  // OpenCV's HoughLinesP draws its random order from a fixed seed: the result is deterministic.
  cv::HoughLinesP(occupied, segments, options.rho_px, options.theta_rad, options.votes,
                  options.min_length_m / resolution, options.max_gap_m / resolution);
  cv::Mat out(radar_states.size(), CV_8UC1, cv::Scalar(static_cast<int>(CellState::kUnknown)));
  out.setTo(static_cast<int>(CellState::kFree),
            radar_states != static_cast<uint8_t>(CellState::kUnknown));
  for (const cv::Vec4i& s : segments) {
    cv::line(out, {s[0], s[1]}, {s[2], s[3]}, cv::Scalar(static_cast<int>(CellState::kOccupied)),
             options.thickness_px, cv::LINE_8);
  }
  if (lines != nullptr) *lines = segments;
  return out;
}

RosMap FitLineMap(const RosMap& radar, const LineFitOptions& options) {
  RosMap out = radar;
  out.image = PixelsOf(FitLineStates(StatesOf(radar, "radar map"), radar.resolution, options));
  out.thresholds = MapThresholds{};
  out.mode = "trinary";
  return out;
}

}  // namespace millimap::mapping
