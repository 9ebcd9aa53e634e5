#include "mapping/map_alignment.h"

#include <cmath>
#include <sstream>

#include "sim/core/error.h"

namespace millimap::mapping {
namespace {

void RequireUsable(const RosMap& map, const std::string& name) {
  RequireInput(!map.image.empty(), name, "the map image is empty");
  RequireInput(map.image.type() == CV_8UC1, name, "expected an 8-bit single-channel image");
  RequireInput(map.resolution > 0 && std::isfinite(map.resolution), name,
               "resolution: expected a positive number of metres per pixel");
}

}  // namespace

cv::Mat StatesOf(const RosMap& map, const std::string& name) {
  RequireUsable(map, name);
  uint8_t table[256];
  for (int p = 0; p < 256; ++p) {
    table[p] = static_cast<uint8_t>(ClassifyPixel(static_cast<uint8_t>(p), map.thresholds));
  }
  cv::Mat states(map.image.size(), CV_8UC1);
  for (int r = 0; r < states.rows; ++r) {
    const uint8_t* in = map.image.ptr<uint8_t>(r);
    uint8_t* out = states.ptr<uint8_t>(r);
    for (int c = 0; c < states.cols; ++c) out[c] = table[in[c]];
  }
  return states;
}

cv::Mat PixelsOf(const cv::Mat& states) {
  cv::Mat pixels(states.size(), CV_8UC1);
  for (int r = 0; r < states.rows; ++r) {
    const uint8_t* in = states.ptr<uint8_t>(r);
    uint8_t* out = pixels.ptr<uint8_t>(r);
    for (int c = 0; c < states.cols; ++c) out[c] = PixelFor(static_cast<CellState>(in[c]));
  }
  return pixels;
}

bool SameGrid(const RosMap& a, const RosMap& b) {
  return a.image.size() == b.image.size() && std::abs(a.resolution - b.resolution) < 1e-9 &&
         (a.origin - b.origin).cwiseAbs().maxCoeff() < 1e-9;
}

cv::Mat AlignStates(const RosMap& map, const RosMap& reference, const std::string& name) {
  RequireUsable(reference, "reference map");
  const cv::Mat states = StatesOf(map, name);
  if (SameGrid(map, reference)) return states;
  const double ratio = reference.resolution / map.resolution;
  if (ratio > 4.0 || ratio < 0.25) {
    std::ostringstream what;
    what << "resolution " << map.resolution << " m differs from the reference's "
         << reference.resolution << " m by more than 4x; resample the map first";
    ThrowInputError(name, what.str());
  }
  const int n = std::max(1, static_cast<int>(std::ceil(ratio - 1e-9)));
  // Reference pixel (row, col) -> its frame (u, v) -> world -> the map's frame (map_server:
  // the origin is the lower-left pixel's corner, rotated by the origin's yaw; row 0 is the top).
  const double cr = std::cos(reference.origin.z()), sr = std::sin(reference.origin.z());
  const double cm = std::cos(map.origin.z()), sm = std::sin(map.origin.z());
  const int rows = reference.image.rows, cols = reference.image.cols;
  cv::Mat aligned(rows, cols, CV_8UC1, cv::Scalar(static_cast<int>(CellState::kUnknown)));
  int64_t overlap = 0;
  for (int row = 0; row < rows; ++row) {
    uint8_t* out = aligned.ptr<uint8_t>(row);
    for (int col = 0; col < cols; ++col) {
      bool any_occupied = false, any_free = false, any_inside = false;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const double u = (col + (j + 0.5) / n) * reference.resolution;
          const double v = (rows - row - 1 + (i + 0.5) / n) * reference.resolution;
          const double wx = reference.origin.x() + cr * u - sr * v;
          const double wy = reference.origin.y() + sr * u + cr * v;
          const double dx = wx - map.origin.x(), dy = wy - map.origin.y();
          const double mu = (cm * dx + sm * dy) / map.resolution;
          const double mv = (-sm * dx + cm * dy) / map.resolution;
          const int mc = static_cast<int>(std::floor(mu));
          const int mr = states.rows - 1 - static_cast<int>(std::floor(mv));
          if (mc < 0 || mr < 0 || mc >= states.cols || mr >= states.rows) continue;
          any_inside = true;
          const auto s = static_cast<CellState>(states.at<uint8_t>(mr, mc));
          any_occupied |= s == CellState::kOccupied;
          any_free |= s == CellState::kFree;
        }
      }
      overlap += any_inside ? 1 : 0;
      const CellState s = any_occupied ? CellState::kOccupied
                          : any_free   ? CellState::kFree
                                       : CellState::kUnknown;
      out[col] = static_cast<uint8_t>(s);
    }
  }
  RequireInput(overlap > 0, name, "the map does not overlap the reference map's area");
  return aligned;
}

}  // namespace millimap::mapping
