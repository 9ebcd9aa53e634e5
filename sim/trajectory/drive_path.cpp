#include "sim/trajectory/drive_path.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/core/error.h"
#include "sim/trajectory/trajectory.h"

namespace millimap {

Eigen::Vector3d DrivePrimitive::At(double s) const {
  switch (kind) {
    case Kind::kLine:
      return {start.x() + s * std::cos(heading), start.y() + s * std::sin(heading), heading};
    case Kind::kArc: {
      // Circle of radius 1/k: position = start + (sin(h + k s) - sin h, cos h - cos(h + k s)) / k.
      const double h = heading + curvature * s;
      return {start.x() + (std::sin(h) - std::sin(heading)) / curvature,
              start.y() + (std::cos(heading) - std::cos(h)) / curvature, h};
    }
    case Kind::kTurn:
      break;
  }
  return {start.x(), start.y(), heading + turn};
}

std::string DrivePrimitive::ToString() const {
  std::ostringstream s;
  const char* names[] = {"line", "arc", "turn"};
  s << "DrivePrimitive(" << names[static_cast<int>(kind)] << " from (" << start.x() << ", "
    << start.y() << ") heading " << heading << ", length " << length << ", curvature " << curvature
    << ", turn " << turn << ")";
  return s.str();
}

const FieldTable<SmoothingOptions>& SmoothingFields() {
  using S = SmoothingOptions;
  static const FieldTable<SmoothingOptions> table = {
      // Checked against min_radius_m in IsValid.
      Field("max_radius_m", &S::max_radius_m, AnyValue(), "largest fillet arc at corners, m"),
      Field("min_radius_m", &S::min_radius_m, Above(0, "m"),
            "corners tighter than this turn on the spot, m"),
      Field("max_fillet_turn_rad", &S::max_fillet_turn_rad, Within("()", 0, M_PI, "rad"),
            "sharper corners (about 150 deg) turn on the spot, rad"),
  };
  return table;
}

// The rules of each key are in the table above; what follows checks keys against each other.
bool SmoothingOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (!CheckFields(SmoothingFields(), *this, error)) return false;
  if (!(max_radius_m >= min_radius_m)) return fail("max_radius_m: expected >= min_radius_m");
  if (shortcut_lookahead < 1) return fail("shortcut_lookahead: expected >= 1");
  return true;
}

std::vector<Eigen::Vector2d> ShortcutPath(const ClearanceMap& map,
                                          const std::vector<Eigen::Vector2d>& points,
                                          double clearance, size_t lookahead) {
  if (points.size() <= 2) return points;
  std::vector<Eigen::Vector2d> out{points.front()};
  size_t i = 0;
  while (i + 1 < points.size()) {
    size_t next = i + 1;  // neighbouring planner cells are always clear
    const size_t last = std::min(points.size() - 1, i + lookahead);
    for (size_t j = last; j > i + 1; --j) {
      if (map.SegmentClear(points[i], points[j], clearance)) {
        next = j;
        break;
      }
    }
    out.push_back(points[next]);
    i = next;
  }
  return out;
}

namespace {

DrivePrimitive Line(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  DrivePrimitive p;
  p.kind = DrivePrimitive::Kind::kLine;
  p.start = a;
  p.heading = std::atan2(b.y() - a.y(), b.x() - a.x());
  p.length = (b - a).norm();
  return p;
}

DrivePrimitive Turn(const Eigen::Vector2d& at, double heading, double turn) {
  DrivePrimitive p;
  p.kind = DrivePrimitive::Kind::kTurn;
  p.start = at;
  p.heading = heading;
  p.turn = turn;
  return p;
}

bool ArcClear(const ClearanceMap& map, const DrivePrimitive& arc, double clearance) {
  const int steps = 1 + static_cast<int>(arc.length / (0.25 * map.resolution()));
  for (int i = 0; i <= steps; ++i) {
    const Eigen::Vector3d p = arc.At(arc.length * i / steps);
    if (map.ClearanceAt(p.head<2>()) < clearance + 0.125 * map.resolution()) return false;
  }
  return true;
}

}  // namespace

std::vector<DrivePrimitive> BuildDrivePath(const ClearanceMap& map,
                                           const std::vector<Eigen::Vector2d>& polyline,
                                           double start_heading, double clearance,
                                           const SmoothingOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) ThrowInputError("SmoothingOptions", error);
  std::vector<Eigen::Vector2d> pts;
  for (const auto& p : polyline) {
    if (pts.empty() || (p - pts.back()).norm() > 1e-9) pts.push_back(p);
  }
  std::vector<DrivePrimitive> out;
  if (pts.empty()) return out;
  double heading = start_heading;
  Eigen::Vector2d position = pts[0];
  auto turn_to = [&](double new_heading) {
    const double turn = WrapAngle(new_heading - heading);
    if (std::abs(turn) > 1e-9) out.push_back(Turn(position, heading, turn));
    heading = new_heading;
  };
  for (size_t i = 0; i + 1 < pts.size(); ++i) {
    const Eigen::Vector2d a = pts[i], b = pts[i + 1];
    const Eigen::Vector2d dir = (b - a).normalized();
    turn_to(std::atan2(dir.y(), dir.x()));
    // Straight to b, less the tangent length of a fillet at b.
    Eigen::Vector2d line_end = b;
    DrivePrimitive arc;
    bool has_arc = false;
    if (i + 2 < pts.size()) {
      const Eigen::Vector2d out_dir = (pts[i + 2] - b).normalized();
      const double delta = WrapAngle(std::atan2(out_dir.y(), out_dir.x()) - heading);
      const double half = std::abs(delta) / 2;
      if (std::abs(delta) > 1e-6 && std::abs(delta) <= options.max_fillet_turn_rad) {
        // Tangent length t = r tan(delta / 2), within half of each segment (the other half
        // belongs to the neighbouring corner).
        const double room = 0.5 * std::min((b - position).norm(), (pts[i + 2] - b).norm());
        double radius = std::min(options.max_radius_m, room / std::tan(half));
        for (int attempt = 0; attempt < 4 && radius >= options.min_radius_m; ++attempt) {
          const double tangent = radius * std::tan(half);
          arc.kind = DrivePrimitive::Kind::kArc;
          arc.start = b - dir * tangent;
          arc.heading = heading;
          arc.curvature = (delta > 0 ? 1 : -1) / radius;
          arc.length = radius * std::abs(delta);
          if (ArcClear(map, arc, clearance)) {
            has_arc = true;
            line_end = arc.start;
            break;
          }
          radius *= 0.5;
        }
      }
    }
    if ((line_end - position).norm() > 1e-9) out.push_back(Line(position, line_end));
    position = line_end;
    if (has_arc) {
      out.push_back(arc);
      const Eigen::Vector3d end = arc.At(arc.length);
      position = end.head<2>();
      heading = end.z();
      // The next segment starts at the arc's end, on the segment b -> pts[i + 2].
      pts[i + 1] = position;
    }
  }
  return out;
}

}  // namespace millimap
