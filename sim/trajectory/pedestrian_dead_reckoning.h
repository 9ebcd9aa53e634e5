#pragma once
// Hand-held mode: a person carries the sensor rig at chest height along a walking route.
//  - Ground truth: the planar route (from the coverage planner with walking limits), raised to
//    chest height with the walking bob: the body's centre of mass rises and falls once per
//    step (inverted-pendulum gait), z = h + A cos(2 pi s / L) for walked distance s and step
//    length L, and sways sideways once per stride (two steps), y_side = B sin(pi s / L).
//  - Step events: one every L metres walked, i.e. about cadence = speed / L (1.8 Hz at
//    1.26 m/s with L = 0.7 m, a typical adult walk).
//  - Pedestrian dead reckoning (Harle 2013, "A survey of indoor inertial positioning systems
//    for pedestrians"): at each step the estimate advances by the estimated step length along
//    the estimated heading. Step-length error: a relative bias plus relative noise per step;
//    heading: the true heading plus a gyro-bias random walk (sigma * sqrt(dt)) plus noise per
//    step. The estimate carries no bob (z = h).

#include <cstdint>
#include <string>
#include <vector>

#include "sim/core/field_table.h"
#include "sim/core/ros_map.h"
#include "sim/trajectory/coverage_route.h"
#include "sim/trajectory/trajectory.h"

namespace millimap {

struct HandheldOptions {
  CoverageOptions route = WalkingRoute();  // route planning with walking limits
  double step_length_m = 0.7;              // true step length L, m
  double chest_height_m = 1.3;             // rig height h, m
  double bob_amplitude_m = 0.025;          // vertical bob A (about 5 cm peak to peak), m
  double sway_amplitude_m = 0.02;          // sideways sway B, m
  double step_length_bias = 0.0;           // relative bias of the estimated step length
  double step_length_noise = 0.05;         // relative std of the estimated step length, per step
  double heading_noise_rad = 0.02;         // heading noise per step, rad (std)
  double heading_random_walk_rad_per_sqrt_s = 0.005;  // gyro bias random walk, rad/sqrt(s)

  // Pedestrian defaults for `route`: 1.26 m/s (1.8 steps/s of 0.7 m), brisk turns, 0.25 m
  // clearance: a person walks through every door of a building, and on the 0.1 m planning grid
  // 0.3 m (a shoulder's half-width) passes doorways of 0.90 m and up only, not all doors.
  static CoverageOptions WalkingRoute();
  bool IsValid(std::string* error) const;
};

// Its keys but route: (a route map, CoverageFields()), rules and comments.
const FieldTable<HandheldOptions>& HandheldFields();

struct HandheldRun {
  Trajectory truth;                // rig poses, with bob and sway
  Trajectory pdr;                  // dead-reckoning estimate, keyframes at the step events
  std::vector<double> step_times;  // s
  CoverageRoute route;             // the planar route walked
};

// InputError as PlanCoverageRoute for a map without reachable space.
HandheldRun SimulateHandheld(const RosMap& map, const HandheldOptions& options, uint64_t seed);

// The parts, for other routes: bob and sway on a planar trajectory, and PDR along it.
Trajectory AddWalkingMotion(const Trajectory& planar, const HandheldOptions& options);
Trajectory DeadReckon(const Trajectory& planar, const HandheldOptions& options, uint64_t seed,
                      std::vector<double>* step_times);

}  // namespace millimap
