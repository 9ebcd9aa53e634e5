#include "sim/recording/recording_update.h"

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/recording/imu_file.h"
#include "sim/recording/pose_file.h"
#include "sim/recording/record_codec.h"
#include "sim/recording/recording_header.h"

namespace millimap {

namespace {

// Rewrites one text file of `dir` and the header's count of it, in the order the header file
// describes; InputError when the items' times go back.
template <typename Item, typename Format>
void Replace(const std::string& dir, const char* file, const std::vector<Item>& items,
             size_t RecordingHeader::*count, Format&& format) {
  const std::string header_path = dir + "/" + kRecordingHeaderFile;
  RecordingHeader header = ParseHeader(ReadWholeFile(header_path), header_path);
  for (size_t i = 1; i < items.size(); ++i) {
    RequireInput(items[i].t >= items[i - 1].t, dir + "/" + file,
                 "entry " + std::to_string(i) + " is earlier than the one before");
  }
  const bool complete = header.complete;
  header.complete = false;
  WriteFileAtomic(header_path, HeaderToYaml(header));
  WriteFileAtomic(dir + "/" + file, format(items));
  header.*count = items.size();
  header.complete = complete;
  WriteFileAtomic(header_path, HeaderToYaml(header));
}

}  // namespace

void ReplaceOdomPoses(const std::string& dir, const std::vector<PoseStamped>& poses) {
  Replace(dir, kPosesOdomFile, poses, &RecordingHeader::poses_odom, FormatPoses);
}

void ReplaceImuSamples(const std::string& dir, const std::vector<ImuSample>& samples) {
  Replace(dir, kImuFile, samples, &RecordingHeader::imu, FormatImuSamples);
}

}  // namespace millimap
