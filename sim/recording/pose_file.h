#pragma once
// Pose text files (poses_truth.txt, poses_odom.txt): one pose per line,
//   t x y z qx qy qz qw
// separated by single spaces, numbers in their shortest round-trip decimal form (so a file reads
// back bit-exactly). This is the TUM RGB-D trajectory format, which evo and most SLAM
// evaluation tools read. Lines starting with '#' and blank lines are ignored when reading.

#include <string>
#include <vector>

#include "sim/recording/recording.h"

namespace millimap {

std::string FormatPoseLine(const PoseStamped& pose);  // without the newline
std::string FormatPoses(const std::vector<PoseStamped>& poses);

// Parses a pose file's text. Errors (InputError "file:line: ...") for a line without exactly 8
// finite numbers, a quaternion whose norm is not 1 (within 1e-3), or a time earlier than the
// line before. `expected_count` < 0 accepts any count; otherwise a different count is an error.
std::vector<PoseStamped> ParsePoses(const std::string& text, const std::string& file,
                                    long expected_count = -1);

// Reads and parses a pose file (missing file: InputError naming it).
std::vector<PoseStamped> ReadPoseFile(const std::string& path, long expected_count = -1);

}  // namespace millimap
