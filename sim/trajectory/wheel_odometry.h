#pragma once
// Wheel odometry of a differential-drive robot: what its encoders make of the true motion.
//
// Default model (Borenstein & Feng, "Measurement and correction of systematic odometry errors
// in mobile robots", IEEE Trans. Robotics and Automation 12(6), 1996; the UMBmark paper): the
// odometry integrates the wheels' travel with nominal wheel diameters and wheelbase, while the
// real robot has
//   Ed = D_R / D_L          (unequal wheel diameters: a curve when it thinks it drives straight),
//   Eb = b_actual / b_nominal (effective wheelbase: every turn is misjudged by the factor Eb),
//   Es = D_average / D_nominal (scale of every distance; UMBmark leaves it to a tape measure),
// and each wheel's measured travel carries a random error of variance k |s| for a travel s
// (independent per wheel, growing with the distance rolled; the error model of Chong & Kleeman,
// "Accurate odometry and error modelling for a mobile robot", ICRA 1997).
// Between two keyframes of the truth the body moves ds along its mid heading and turns dtheta;
// the wheels roll s_R,L = ds +- (Eb b / 2) dtheta; the encoders report
//   s_R^ = s_R (Ed + 1) / (2 Ed Es) + N(0, k |s_R|),  s_L^ = s_L (Ed + 1) / (2 Es) + N(0, k |s_L|)
// (D_R = 2 Ed / (Ed + 1) D_a, D_L = 2 / (Ed + 1) D_a: Borenstein & Feng's wheel correction
// factors c_R = 2 / (1 / Ed + 1), c_L = 2 / (Ed + 1) undo it); the odometry
// turns by dtheta^ = (s_R^ - s_L^) / b and moves ds^ = (s_R^ + s_L^) / 2 along its heading
// plus half that turn.
//
// Profiles (OdometryProfile):
//  - "uncalibrated": the TRC LabMate of Borenstein & Feng before calibration: b = 340 mm
//    nominal, 336.17 mm effective (Eb = 0.98874) and Ed = 1.00084 (their measured correction).
//    On the UMBmark 4 m x 4 m square run both ways this gives E_max,syst = 316 mm (paper: 317
//    mm; 232 to 423 mm over their eight uncalibrated runs).
//  - "calibrated" (the default): the same robot after a UMBmark calibration. The paper reports
//    E_max,syst falling from 317 to 21 mm (12 to 35 mm over the eight runs), not the residual
//    Ed and Eb; we keep the measured mix of the two errors and shrink both by 21/317
//    (Ed - 1 = 5.6e-5, Eb - 1 = -7.5e-4), which gives E_max,syst = 21 mm.
//  Both draw the random wheel error k = (0.4 mm)^2 per metre rolled, which reproduces the
//  paper's return-position scatter of about 25 mm per 16 m square (standard error 11.2 mm over
//  five runs). UMBmark drives slowly (0.2 m/s) to avoid slip; faster driving slips more, which
//  this model does not add.
//  - "amcl": ROS AMCL's default alphas (amcl_odometry_model.h), a filter's deliberately
//    pessimistic motion noise, for stress tests.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/core/field_table.h"
#include "sim/trajectory/amcl_odometry_model.h"
#include "sim/trajectory/trajectory.h"

namespace millimap {

// Systematic and random errors of a differential drive (see the top of this file). Defaults:
// the calibrated LabMate.
struct DifferentialDriveErrors {
  double wheelbase_m = 0.34;               // nominal wheelbase b, m (LabMate: 340 mm)
  double diameter_ratio = 1.0000556;       // Ed = D_R / D_L, > 0
  double wheelbase_ratio = 0.999254;       // Eb = b_actual / b_nominal, > 0
  double distance_scale = 1.0;             // Es = D_average / D_nominal, > 0
  double wheel_noise_m_per_sqrt_m = 4e-4;  // sqrt(k): std of a wheel's travel error after 1 m

  bool IsValid(std::string* error) const;
};

struct WheelOdometryOptions {
  enum class Model { kDifferentialDrive, kAmcl };
  Model model = Model::kDifferentialDrive;
  DifferentialDriveErrors wheels;  // kDifferentialDrive
  AmclOdometryNoise amcl;          // kAmcl

  bool IsValid(std::string* error) const;
};

// "calibrated", "uncalibrated" or "amcl" (see above); InputError naming the profile otherwise.
WheelOdometryOptions OdometryProfile(const std::string& name);
const std::vector<std::string>& OdometryProfileNames();

// The keys of the config's odometry: map: `profile` (a word: OdometryProfile sets every value,
// so it comes first and the keys after it override), then the differential drive's keys, in
// use unless the model is kAmcl, and AmclOdometryFields(), in use for kAmcl only.
const FieldTable<DifferentialDriveErrors>& DifferentialDriveFields();
const FieldTable<WheelOdometryOptions>& WheelOdometryFields();

// Odometry poses from the truth: every truth keyframe (differential drive) or one per AMCL
// increment, starting at the true start pose; z and times follow the truth. Seeded: the same
// truth, options and seed give the same poses.
Trajectory SimulateWheelOdometry(const Trajectory& truth, const WheelOdometryOptions& options,
                                 uint64_t seed);

// The differential-drive model alone, drawing from `random`; `errors` must be valid.
Trajectory SimulateDifferentialDriveOdometry(const Trajectory& truth,
                                             const DifferentialDriveErrors& errors, Random& random);

}  // namespace millimap
