#include "sim/trajectory/survey_route.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/core/error.h"
#include "sim/core/random.h"
#include "sim/trajectory/drive_path.h"
#include "sim/trajectory/grid_planner.h"
#include "sim/trajectory/motion_profile.h"

namespace millimap {

const FieldTable<SurveyOptions>& SurveyFields() {
  using S = SurveyOptions;
  static const FieldTable<SurveyOptions> table = {
      Field("standoff_m", &S::standoff_m, Above(0, "m"),
            "distance from the surface at the stop, m"),
      Field("standoff_jitter_m", &S::standoff_jitter_m, AtLeast(0, "m"), "std of that distance, m"),
      Field("angle_jitter_rad", &S::angle_jitter_rad, AtLeast(0, "rad"),
            "std of the settled heading from perpendicular, rad"),
      Field("sweep_half_angle_rad", &S::sweep_half_angle_rad, Within("[]", 0, M_PI, "rad"),
            "sweep +-60 deg (AWR1443 azimuth field of view), rad"),
      Field("sweep_rate_rps", &S::sweep_rate_rps, Above(0, "rad/s"),
            "turn rate while sweeping, rad/s"),
      Field("dwell_s", &S::dwell_s, AtLeast(0, "s"), "time perpendicular at each stop, s"),
      Field("snap_radius_m", &S::snap_radius_m, AtLeast(0, "m"),
            "the stop may move this far to reach free space, m"),
  };
  return table;
}

bool SurveyOptions::IsValid(std::string* error) const {
  return route.IsValid(error) && CheckFields(SurveyFields(), *this, error);
}

std::string SurveyStop::ToString() const {
  std::ostringstream s;
  s << "SurveyStop(target " << target << ", " << millimap::ToString(label) << ", "
    << pose.ToString() << ", " << distance_m << " m, incidence " << incidence_rad << " rad, dwell "
    << dwell_start << ".." << dwell_end << " s)";
  return s.str();
}

SurveyRun PlanSurvey(const RosMap& map, const Pose2D& start,
                     const std::vector<SurveyTarget>& targets, const SurveyOptions& options,
                     uint64_t seed) {
  std::string error;
  if (!options.IsValid(&error)) ThrowInputError("SurveyOptions", error);
  const ClearanceMap clearance(map);
  const GridPlanner planner(clearance, options.route.planner);
  int current = ChooseStartCell(planner, start);
  constexpr uint64_t kSurveyStream = 0x5c4e;
  Random random(seed, kSurveyStream);
  const double z = options.route.body_height_m;
  const MotionLimits& limits = options.route.motion;

  SurveyRun run;
  run.trajectory.Append(MakePose(0, start, z));
  for (size_t i = 0; i < targets.size(); ++i) {
    const SurveyTarget& target = targets[i];
    const std::string what = "survey target " + std::to_string(i);
    const Eigen::Vector2d n2 = target.normal.head<2>();
    RequireInput(n2.norm() > 1e-6, what, "has a vertical normal: no horizontal stop faces it");
    const Eigen::Vector2d normal = n2.normalized();
    // The stop: along the normal at the jittered standoff, facing the surface, jittered.
    const double distance =
        std::max(0.05, options.standoff_m + random.Normal(0, options.standoff_jitter_m));
    const double incidence = random.Normal(0, options.angle_jitter_rad);
    const Eigen::Vector2d stop_point = target.point.head<2>() + distance * normal;
    const double facing = std::atan2(-normal.y(), -normal.x());
    int stop_cell = planner.CellOf(stop_point);
    if (!planner.Traversable(stop_cell)) {
      stop_cell = planner.NearestTraversable(stop_point, options.snap_radius_m);
    }
    RequireInput(stop_cell >= 0, what,
                 "its stop " + std::to_string(distance) + " m in front is not free space with " +
                     std::to_string(options.route.planner.clearance_m) + " m clearance");
    // Drive there (A*, shortcut, arcs), ending exactly at the stop point when it is clear.
    std::vector<Eigen::Vector2d> leg = PlanLeg(planner, current, stop_cell, what);
    const PoseStamped here = run.trajectory.keyframes().back();
    leg.front() = Eigen::Vector2d(here.x, here.y);
    if (planner.Traversable(planner.CellOf(stop_point))) leg.back() = stop_point;
    leg = ShortcutPath(clearance, leg, options.route.planner.clearance_m,
                       options.route.smoothing.shortcut_lookahead);
    const auto drive = BuildDrivePath(clearance, leg, YawOf(here),
                                      options.route.planner.clearance_m, options.route.smoothing);
    AppendDrive(drive, limits, z, here.t, &run.trajectory);
    current = stop_cell;

    SurveyStop stop;
    stop.target = i;
    stop.label = target.label;
    // Sweep: to one edge of the field of view around the normal, across at the sweep rate,
    // then settle at the maximum (perpendicular, with jitter) and dwell.
    AppendTurn(
        WrapAngle(facing - options.sweep_half_angle_rad - YawOf(run.trajectory.keyframes().back())),
        limits, &run.trajectory);
    stop.sweep_start = run.trajectory.end_time();
    MotionLimits sweep = limits;
    sweep.max_turn_rate_rps = std::min(limits.max_turn_rate_rps, options.sweep_rate_rps);
    AppendTurn(2 * options.sweep_half_angle_rad, sweep, &run.trajectory);
    stop.sweep_end = run.trajectory.end_time();
    AppendTurn(WrapAngle(facing + incidence - YawOf(run.trajectory.keyframes().back())), limits,
               &run.trajectory);
    const PoseStamped settled = run.trajectory.keyframes().back();
    stop.pose = Pose2D{settled.x, settled.y, YawOf(settled)};
    // Distance along the normal from the surface plane to the body origin.
    stop.distance_m = (Eigen::Vector2d(settled.x, settled.y) - target.point.head<2>()).dot(normal);
    stop.incidence_rad = WrapAngle(stop.pose.yaw - facing);
    stop.dwell_start = settled.t;
    AppendDwell(options.dwell_s, limits, &run.trajectory);
    stop.dwell_end = run.trajectory.end_time();
    run.stops.push_back(stop);
  }
  return run;
}

const SurveyStop* StopAt(const SurveyRun& run, double t) {
  for (const SurveyStop& stop : run.stops) {
    if (t >= stop.dwell_start && t <= stop.dwell_end) return &stop;
  }
  return nullptr;
}

}  // namespace millimap
