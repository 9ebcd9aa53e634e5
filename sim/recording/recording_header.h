#pragma once
// recording.yaml: the header of a Recording directory, as text and back. Example:
//
//   format: millimap-recording
//   version: 1
//   complete: true           # false while writing or after an interrupted run
//   source: "millimap simulate"
//   scene: "scenes/office.yaml"
//   seed: 42
//   mode: "robot"
//   smoke: {extinction_per_m: 0, description: ""}
//   poses:
//     truth: {file: poses_truth.txt, count: 601, columns: [t, x, y, z, qx, qy, qz, qw]}
//     odom: {file: poses_odom.txt, count: 601, columns: [t, x, y, z, qx, qy, qz, qw]}
//   imu: {file: imu.txt, count: 3000, columns: [t, wx, wy, wz, ax, ay, az]}  # only with an IMU
//   streams:
//     radar:
//       directory: radar     # radar/index.txt + radar/000000.bin ...
//       frames: 600          # frames written so far
//       rate_hz: 10
//       sensor: "TI AWR1443"
//       config: "configs/radar/awr1443.yaml"
//       extrinsic: [0.2, 0, 0.3, 0, 0, 0, 1]   # sensor in body: x y z qx qy qz qw
//       unit: ""             # profiles only: unit of a bin
//       bin_size_m: 0        # profiles only
//       fields:
//         - {name: x, type: float32, unit: m}
//         ...

#include <string>

#include "sim/recording/recording.h"

namespace millimap {

constexpr const char* kRecordingFormatName = "millimap-recording";
constexpr int kRecordingFormatVersion = 1;

std::string HeaderToYaml(const RecordingHeader& header);

// Parses recording.yaml text; `file` names it in errors (InputError "file:line: key ...").
RecordingHeader ParseHeader(const std::string& text, const std::string& file);

}  // namespace millimap
