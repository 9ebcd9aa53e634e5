#pragma once
// Writes a Recording directory (layout in recording.h) as a run produces it. Every file is
// written atomically (WriteFileAtomic): each frame file once, and at every checkpoint the
// index files, the pose files and last recording.yaml with `complete: false` and the counts
// written so far. An interrupted run therefore leaves whole frame files and a header that says
// where it stopped; Finish() writes `complete: true`. RecordingStart::kResume continues such a
// Recording where its header stopped.

#include <chrono>
#include <string>
#include <vector>

#include "sim/recording/recording.h"
#include "sim/recording/stream_index.h"

namespace millimap {

struct RecordingWriterOptions {
  // Wall-clock seconds between checkpoints (index, poses, header rewritten); 0 = after every
  // frame. Checkpoints cost O(frames so far), so long runs want a few seconds.
  double checkpoint_interval_s = 2.0;

  bool IsValid(std::string* error) const;
};

// A new Recording, or the continuation of one an interrupted writer left.
enum class RecordingStart { kNew, kResume };

// Frames written of each stream.
struct FrameCounts {
  size_t radar = 0, lidar = 0, profiles = 0, radar_images = 0;
};

class RecordingWriter {
 public:
  // kNew: creates `dir` and writes an empty, incomplete header. The streams recorded are those
  // with `present` set in `header`; empty field lists get the default layouts (RadarFields(),
  // ...). Counts and `complete` in `header` are ignored. Throws InputError if `dir` is not
  // writable.
  // kResume: continues the incomplete Recording in `dir` that a writer with this `header`
  // began: the frames its recording.yaml counts are kept (files past them are rewritten),
  // poses and IMU samples start empty (the resuming run adds them all again) and the killed
  // writer's temporaries are removed. InputError naming recording.yaml when the Recording is
  // complete, or when its header says other than `header` (scene, seed, streams, configs).
  RecordingWriter(std::string dir, RecordingHeader header, RecordingWriterOptions options = {},
                  RecordingStart start = RecordingStart::kNew);
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  // Frames of one stream must come in non-decreasing time; a frame for a stream not present
  // in the header is a std::logic_error.
  void WriteRadar(const RadarFrame& frame);
  void WriteLidar(const LidarScan& scan);
  void WriteProfile(const RangeProfile& profile);
  // As PNG; its size must be the header's radar_images rows and columns (std::invalid_argument).
  void WriteRadarImage(const RadarImage& image);
  void AddTruthPose(const PoseStamped& pose);
  void AddOdomPose(const PoseStamped& pose);
  void AddImuSample(const ImuSample& sample);  // non-decreasing time (std::invalid_argument)

  // Rewrites index files, pose files and the header (still incomplete).
  void Checkpoint();
  // Final checkpoint with `complete: true`. Nothing may be written after it.
  void Finish();

  FrameCounts frames() const;
  // Forgets the frames past `keep` (each at most frames()); a resuming run that writes frames of
  // two streams in step (radar frames and their images) starts both at the smaller count.
  void KeepFrames(const FrameCounts& keep);
  const std::vector<IndexEntry>& radar_index() const { return radar_index_; }
  const std::vector<IndexEntry>& lidar_index() const { return lidar_index_; }
  const std::vector<IndexEntry>& profile_index() const { return profile_index_; }

  const RecordingHeader& header() const { return header_; }
  const std::string& directory() const { return dir_; }

 private:
  void WriteFrameFile(StreamInfo& stream, std::vector<IndexEntry>& index, const char* subdir,
                      const IndexEntry& entry, const std::string& bytes,
                      const std::string& file_name);
  void ContinueFromDisk();
  void MaybeCheckpoint();
  void WriteCheckpoint(bool complete);

  std::string dir_;
  RecordingHeader header_;
  RecordingWriterOptions options_;
  std::vector<IndexEntry> radar_index_, lidar_index_, profile_index_, image_index_;
  std::vector<PoseStamped> truth_, odom_;
  std::vector<ImuSample> imu_;
  std::chrono::steady_clock::time_point last_checkpoint_;
  bool finished_ = false;
};

}  // namespace millimap
