#pragma once
// imu.txt: the IMU samples of a Recording, one per line,
//   t wx wy wz ax ay az
// (s, rad/s, m/s^2; body frame, REP-103 axes), numbers in their shortest round-trip decimal
// form. Lines starting with '#' and blank lines are ignored when reading. The file exists only
// when the header's `imu.count` is above zero (real rigs with an IMU; the simulator has none).

#include <string>
#include <vector>

#include "sim/recording/recording.h"

namespace millimap {

std::string FormatImuSamples(const std::vector<ImuSample>& samples);

// Parses imu.txt text. InputError "file:line: ..." for a line without exactly 7 finite numbers
// or a time earlier than the line before; `expected_count` >= 0 must match the count.
std::vector<ImuSample> ParseImuSamples(const std::string& text, const std::string& file,
                                       long expected_count = -1);

}  // namespace millimap
