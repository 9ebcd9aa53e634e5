#include "sim/recording/recording_writer.h"

#include <sstream>
#include <stdexcept>

#include "sim/core/atomic_file.h"
#include "sim/core/error.h"
#include "sim/core/image_io.h"
#include "sim/recording/imu_file.h"
#include "sim/recording/pose_file.h"
#include "sim/recording/record_codec.h"
#include "sim/recording/recording_header.h"
#include "sim/recording/recording_reader.h"

namespace millimap {
namespace {

std::string Join(const std::string& dir, const std::string& name) { return dir + "/" + name; }

// Frames are encoded in the default layout or a subset of it that starts with x, y, z (what
// imported data knows); a profile stream may rename its one field.
void PrepareStream(StreamInfo& s, const std::vector<FieldSpec>& default_fields) {
  s.frames = 0;
  if (s.fields.empty()) s.fields = default_fields;
  if (default_fields.size() == 1) {
    if (s.fields.size() != 1 || s.fields[0].type != "float32") {
      throw std::invalid_argument("RecordingWriter: a profile has one float32 field");
    }
    return;
  }
  DefaultColumns(s.fields, default_fields);  // throws std::invalid_argument for other layouts
}

}  // namespace

bool RecordingWriterOptions::IsValid(std::string* error) const {
  if (!(checkpoint_interval_s >= 0)) {
    if (error) *error = "key 'checkpoint_interval_s': expected a number >= 0 (s)";
    return false;
  }
  return true;
}

RecordingWriter::RecordingWriter(std::string dir, RecordingHeader header,
                                 RecordingWriterOptions options, RecordingStart start)
    : dir_(std::move(dir)), header_(std::move(header)), options_(options) {
  std::string error;
  if (!options_.IsValid(&error)) ThrowInputError("RecordingWriterOptions", error);
  header_.complete = false;
  header_.poses_truth = header_.poses_odom = header_.imu = 0;
  CreateDirectories(dir_);
  if (header_.radar.present) {
    PrepareStream(header_.radar, RadarFields());
    CreateDirectories(Join(dir_, kRadarDir));
  }
  if (header_.lidar.present) {
    PrepareStream(header_.lidar, LidarFields());
    CreateDirectories(Join(dir_, kLidarDir));
  }
  if (header_.profiles.present) {
    PrepareStream(header_.profiles, ProfileFields());
    if (!header_.profiles.unit.empty()) header_.profiles.fields[0].unit = header_.profiles.unit;
    CreateDirectories(Join(dir_, kProfilesDir));
  }
  if (header_.radar_images.present) {
    StreamInfo& s = header_.radar_images;
    s.frames = 0;
    if (s.fields.empty()) s.fields = RadarImageFields();
    if (s.rows < 1 || s.columns < 1) {
      throw std::invalid_argument("RecordingWriter: radar_images needs rows and columns");
    }
    CreateDirectories(Join(dir_, kRadarImagesDir));
  }
  if (start == RecordingStart::kResume) {
    ContinueFromDisk();
  } else {
    WriteCheckpoint(false);
  }
}

void RecordingWriter::ContinueFromDisk() {
  const std::string header_path = Join(dir_, kRecordingHeaderFile);
  const RecordingReader existing = RecordingReader::Open(dir_);  // validates the files
  if (existing.header().complete) ThrowInputError(header_path, "complete: nothing to resume");
  // The same header but for the counts: the same run, cut short.
  RecordingHeader was = existing.header();
  for (StreamInfo* s : {&was.radar, &was.lidar, &was.profiles, &was.radar_images}) s->frames = 0;
  was.poses_truth = was.poses_odom = was.imu = 0;
  const std::string ours = HeaderToYaml(header_), theirs = HeaderToYaml(was);
  if (ours != theirs) {
    std::istringstream a(ours), b(theirs);
    std::string line_a, line_b;
    while (std::getline(a, line_a) && std::getline(b, line_b) && line_a == line_b) {
    }
    ThrowInputError(header_path, "made by another run, cannot resume it: it says '" + line_b +
                                     "' where this run would write '" + line_a + "'");
  }
  // The index entries the header counts (an index may list more: checkpoint order).
  auto load = [&](StreamInfo& stream, size_t frames, const char* subdir, bool with_label,
                  std::vector<IndexEntry>& index) {
    if (!stream.present) return;
    const std::string file = Join(Join(dir_, subdir), kIndexFile);
    index = ParseIndex(ReadWholeFile(file), file, with_label, frames, false);
    index.resize(frames);
    stream.frames = frames;
    RemoveStaleTemporaries(Join(dir_, subdir));
  };
  const RecordingHeader& on_disk = existing.header();
  load(header_.radar, on_disk.radar.frames, kRadarDir, false, radar_index_);
  load(header_.lidar, on_disk.lidar.frames, kLidarDir, false, lidar_index_);
  load(header_.profiles, on_disk.profiles.frames, kProfilesDir, true, profile_index_);
  load(header_.radar_images, on_disk.radar_images.frames, kRadarImagesDir, false, image_index_);
  RemoveStaleTemporaries(dir_);
  last_checkpoint_ = std::chrono::steady_clock::now();
}

FrameCounts RecordingWriter::frames() const {
  return {radar_index_.size(), lidar_index_.size(), profile_index_.size(), image_index_.size()};
}

void RecordingWriter::KeepFrames(const FrameCounts& keep) {
  auto keep_first = [](StreamInfo& stream, std::vector<IndexEntry>& index, size_t n) {
    if (n > index.size()) throw std::invalid_argument("RecordingWriter: KeepFrames past the end");
    index.resize(n);
    stream.frames = n;
  };
  keep_first(header_.radar, radar_index_, keep.radar);
  keep_first(header_.lidar, lidar_index_, keep.lidar);
  keep_first(header_.profiles, profile_index_, keep.profiles);
  keep_first(header_.radar_images, image_index_, keep.radar_images);
}

void RecordingWriter::WriteFrameFile(StreamInfo& stream, std::vector<IndexEntry>& index,
                                     const char* subdir, const IndexEntry& entry,
                                     const std::string& bytes, const std::string& file_name) {
  if (finished_) throw std::logic_error("RecordingWriter: write after Finish()");
  if (!stream.present) {
    throw std::logic_error(std::string("RecordingWriter: stream '") + subdir +
                           "' is not in the header");
  }
  if (!index.empty() && entry.time < index.back().time) {
    throw std::invalid_argument(std::string("RecordingWriter: ") + subdir +
                                " frame time goes back");
  }
  WriteFileAtomic(Join(Join(dir_, subdir), file_name), bytes);
  index.push_back(entry);
  stream.frames = index.size();
  MaybeCheckpoint();
}

void RecordingWriter::WriteRadar(const RadarFrame& frame) {
  WriteFrameFile(header_.radar, radar_index_, kRadarDir,
                 IndexEntry{frame.time, frame.points.size(), SemanticClass::kOther},
                 EncodeRadarPoints(frame.points, header_.radar.fields),
                 FrameFileName(radar_index_.size()));
}

void RecordingWriter::WriteLidar(const LidarScan& scan) {
  WriteFrameFile(header_.lidar, lidar_index_, kLidarDir,
                 IndexEntry{scan.time, scan.points.size(), SemanticClass::kOther},
                 EncodeLidarPoints(scan.points, header_.lidar.fields),
                 FrameFileName(lidar_index_.size()));
}

void RecordingWriter::WriteProfile(const RangeProfile& profile) {
  WriteFrameFile(header_.profiles, profile_index_, kProfilesDir,
                 IndexEntry{profile.time, profile.bins.size(), profile.label},
                 EncodeFloats(profile.bins),
                 FrameFileName(profile_index_.size()));
}

void RecordingWriter::WriteRadarImage(const RadarImage& image) {
  const StreamInfo& s = header_.radar_images;
  if (s.present && (image.rows != s.rows || image.columns != s.columns ||
                    image.pixels.size() != size_t(image.rows) * image.columns)) {
    throw std::invalid_argument("RecordingWriter: radar image of " + std::to_string(image.rows) +
                                " x " + std::to_string(image.columns) + ", the stream's are " +
                                std::to_string(s.rows) + " x " + std::to_string(s.columns));
  }
  const cv::Mat pixels(image.rows, image.columns, CV_8UC1,
                       const_cast<uint8_t*>(image.pixels.data()));
  WriteFrameFile(header_.radar_images, image_index_, kRadarImagesDir,
                 IndexEntry{image.time, image.pixels.size(), SemanticClass::kOther},
                 s.present ? EncodePng(pixels) : std::string(), ImageFileName(image_index_.size()));
}

void RecordingWriter::AddTruthPose(const PoseStamped& pose) {
  if (finished_) throw std::logic_error("RecordingWriter: pose after Finish()");
  truth_.push_back(pose);
}

void RecordingWriter::AddOdomPose(const PoseStamped& pose) {
  if (finished_) throw std::logic_error("RecordingWriter: pose after Finish()");
  odom_.push_back(pose);
}

void RecordingWriter::AddImuSample(const ImuSample& sample) {
  if (finished_) throw std::logic_error("RecordingWriter: IMU sample after Finish()");
  if (!imu_.empty() && sample.t < imu_.back().t) {
    throw std::invalid_argument("RecordingWriter: IMU time goes back");
  }
  imu_.push_back(sample);
}

void RecordingWriter::Checkpoint() {
  if (finished_) throw std::logic_error("RecordingWriter: checkpoint after Finish()");
  WriteCheckpoint(false);
}

void RecordingWriter::Finish() {
  if (finished_) return;
  WriteCheckpoint(true);
  finished_ = true;
}

void RecordingWriter::MaybeCheckpoint() {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint_).count();
  if (elapsed >= options_.checkpoint_interval_s) WriteCheckpoint(false);
}

void RecordingWriter::WriteCheckpoint(bool complete) {
  // Data files first, the header last: a header never counts more than the files hold.
  if (header_.radar.present) {
    WriteFileAtomic(Join(Join(dir_, kRadarDir), kIndexFile), FormatIndex(radar_index_, false));
  }
  if (header_.lidar.present) {
    WriteFileAtomic(Join(Join(dir_, kLidarDir), kIndexFile), FormatIndex(lidar_index_, false));
  }
  if (header_.profiles.present) {
    WriteFileAtomic(Join(Join(dir_, kProfilesDir), kIndexFile), FormatIndex(profile_index_, true));
  }
  if (header_.radar_images.present) {
    WriteFileAtomic(Join(Join(dir_, kRadarImagesDir), kIndexFile),
                    FormatIndex(image_index_, false));
  }
  WriteFileAtomic(Join(dir_, kPosesTruthFile), FormatPoses(truth_));
  WriteFileAtomic(Join(dir_, kPosesOdomFile), FormatPoses(odom_));
  if (!imu_.empty()) WriteFileAtomic(Join(dir_, kImuFile), FormatImuSamples(imu_));
  header_.imu = imu_.size();
  header_.poses_truth = truth_.size();
  header_.poses_odom = odom_.size();
  header_.complete = complete;
  WriteFileAtomic(Join(dir_, kRecordingHeaderFile), HeaderToYaml(header_));
  last_checkpoint_ = std::chrono::steady_clock::now();
}

}  // namespace millimap
