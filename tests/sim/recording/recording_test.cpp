// Round trips, determinism, interrupted runs and clear errors for the Recording format.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "sim/core/error.h"
#include "sim/recording/pose_file.h"
#include "sim/recording/record_codec.h"
#include "sim/recording/recording_header.h"
#include "sim/recording/recording_reader.h"
#include "tests/sim/recording/recording_test_util.h"
#include "tests/support/input_error.h"

namespace millimap {
namespace {

using testing_util::FreshDir;
using testing_util::WriteSmallRecording;
namespace fs = std::filesystem;

// All files of a directory tree with their bytes, for byte-for-byte comparison.
std::map<std::string, std::string> TreeBytes(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) {
      files[fs::relative(e.path(), dir).string()] = ReadWholeFile(e.path().string());
    }
  }
  return files;
}

// Expects `f` to throw an InputError whose message contains `needle`.
template <typename F>
void ExpectInputErrorNaming(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "no InputError; expected one naming " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(RecordingTest, RoundTripsBitExactly) {
  const std::string dir = FreshDir("roundtrip");
  const auto written = WriteSmallRecording(dir, 7, 12);
  const RecordingReader reader = RecordingReader::Open(dir);
  EXPECT_TRUE(reader.header().complete);
  EXPECT_EQ(reader.header().scene, testing_util::MakeHeader().scene);
  EXPECT_EQ(reader.header().seed, 1234567890123ull);
  EXPECT_EQ(reader.header().smoke_extinction_per_m, 0.75);
  EXPECT_EQ(reader.header().radar.extrinsic.Numbers(),
            (std::vector<double>{0.2, 0, 0.3, 0, 0, 0, 1}));
  EXPECT_EQ(reader.header().radar.fields, RadarFields());
  EXPECT_EQ(reader.header().profiles.fields[0].unit, "dB");
  ASSERT_EQ(reader.num_radar_frames(), 12u);
  ASSERT_EQ(reader.num_lidar_scans(), 12u);
  ASSERT_EQ(reader.num_profiles(), 12u);
  for (size_t i = 0; i < 12; ++i) {
    EXPECT_EQ(reader.ReadRadar(i), written.radar[i]) << i;
    EXPECT_EQ(reader.ReadLidar(i), written.lidar[i]) << i;
    EXPECT_EQ(reader.ReadProfile(i), written.profiles[i]) << i;
    // Bit-exact, not merely equal (0.0 == -0.0): compare the encoded bytes too.
    EXPECT_EQ(EncodeRadarPoints(reader.ReadRadar(i).points),
              EncodeRadarPoints(written.radar[i].points));
    EXPECT_EQ(EncodeFloats(reader.ReadProfile(i).bins), EncodeFloats(written.profiles[i].bins));
  }
  EXPECT_EQ(reader.truth_poses(), written.truth);
  EXPECT_EQ(reader.odom_poses(), written.odom);
}

TEST(RecordingTest, SameSeedSameBytes) {
  const std::string a = FreshDir("same_a"), b = FreshDir("same_b"), c = FreshDir("same_c");
  WriteSmallRecording(a, 99, 5);
  WriteSmallRecording(b, 99, 5, true, /*checkpoint_s=*/1000);  // checkpoints don't matter
  WriteSmallRecording(c, 100, 5);
  EXPECT_EQ(TreeBytes(a), TreeBytes(b));
  EXPECT_NE(TreeBytes(a), TreeBytes(c));
}

TEST(RecordingTest, InterruptedRunLeavesCompleteFramesAndSaysWhereItStopped) {
  const std::string dir = FreshDir("interrupted");
  WriteSmallRecording(dir, 3, 4, /*finish=*/false);
  const RecordingReader reader = RecordingReader::Open(dir);
  EXPECT_FALSE(reader.header().complete);
  EXPECT_EQ(reader.num_radar_frames(), 4u);
  EXPECT_EQ(reader.num_profiles(), 4u);
  // The last checkpoint came after the 4th profile, before the 4th poses were added.
  EXPECT_EQ(reader.truth_poses().size(), 3u);
  EXPECT_NO_THROW(reader.ReadLidar(3));
}

TEST(RecordingTest, ReadersRefuseAnInterruptedRunUnlessAllowed) {
  const std::string dir = FreshDir("refused");
  WriteSmallRecording(dir, 3, 4, /*finish=*/false);
  ExpectInputErrorNaming([&] { RecordingReader::Open(dir, IncompleteRuns::kRefuse); },
                         dir + "/recording.yaml: incomplete (an interrupted run): 4 radar frames, "
                               "4 lidar scans, 4 range profiles, ");
  ExpectInputErrorNaming([&] { RecordingReader::Open(dir, IncompleteRuns::kRefuse); },
                         "; --allow-incomplete uses what it holds");
  EXPECT_EQ(RecordingReader::Open(dir, IncompleteRuns::kAllow).num_radar_frames(), 4u);
  const std::string whole = FreshDir("whole");
  WriteSmallRecording(whole, 3, 4);
  EXPECT_NO_THROW(RecordingReader::Open(whole, IncompleteRuns::kRefuse));
}

TEST(RecordingTest, AResumedWriterFinishesTheBytesOfAnUninterruptedOne) {
  const std::string whole = FreshDir("resume_whole"), cut = FreshDir("resume_cut");
  const auto w = WriteSmallRecording(whole, 3, 9);
  {
    RecordingWriter writer(cut, testing_util::MakeHeader(), RecordingWriterOptions{0});
    for (size_t i = 0; i < 5; ++i) {
      writer.WriteRadar(w.radar[i]);
      writer.WriteLidar(w.lidar[i]);
      writer.WriteProfile(w.profiles[i]);
      writer.AddTruthPose(w.truth[i]);
    }
    writer.WriteRadar(w.radar[5]);  // its checkpoint comes, the lidar scan does not
  }  // killed: no Finish
  // What a writer killed mid-file leaves (of a process id above Linux's pid_max).
  std::ofstream(cut + "/lidar/.000005.tmp99999999.bin") << "half";
  RecordingWriter resumed(cut, testing_util::MakeHeader(), RecordingWriterOptions{0},
                          RecordingStart::kResume);
  const FrameCounts done = resumed.frames();
  EXPECT_EQ(done.radar, 6u);
  EXPECT_EQ(done.lidar, 5u);
  EXPECT_EQ(done.profiles, 5u);
  EXPECT_FALSE(fs::exists(cut + "/lidar/.000005.tmp99999999.bin"));
  resumed.KeepFrames({5, 5, 5, 0});  // as a run that writes its streams in step
  for (size_t i = 0; i < 9; ++i) {
    if (i >= 5) {
      resumed.WriteRadar(w.radar[i]);
      resumed.WriteLidar(w.lidar[i]);
      resumed.WriteProfile(w.profiles[i]);
    }
    resumed.AddTruthPose(w.truth[i]);  // poses start empty: all of them again
    resumed.AddOdomPose(w.odom[i]);
  }
  resumed.Finish();
  EXPECT_EQ(TreeBytes(cut), TreeBytes(whole));
}

TEST(RecordingTest, AWriterResumesOnlyAnInterruptedRecordingOfTheSameHeader) {
  const std::string cut = FreshDir("resume_other"), whole = FreshDir("resume_done");
  WriteSmallRecording(cut, 3, 4, /*finish=*/false);
  RecordingHeader other = testing_util::MakeHeader();
  other.seed = 5;
  ExpectInputErrorNaming(
      [&] { RecordingWriter(cut, other, {}, RecordingStart::kResume); },
      cut + "/recording.yaml: made by another run, cannot resume it: it says 'seed: "
            "1234567890123' where this run would write 'seed: 5'");
  WriteSmallRecording(whole, 3, 4);
  ExpectInputErrorNaming(
      [&] { RecordingWriter(whole, testing_util::MakeHeader(), {}, RecordingStart::kResume); },
      whole + "/recording.yaml: complete: nothing to resume");
}

TEST(RecordingTest, HeaderNamesEveryField) {
  const std::string dir = FreshDir("header");
  WriteSmallRecording(dir, 1, 1);
  const std::string yaml = ReadWholeFile(dir + "/recording.yaml");
  for (const char* needle :
       {"complete: true", "frames: 1", "{name: \"snr_db\", type: \"float32\", unit: \"dB\"}",
        "{name: \"ring\"", "rate_hz: 10", "seed: 1234567890123"}) {
    EXPECT_NE(yaml.find(needle), std::string::npos) << needle << "\n" << yaml;
  }
}

TEST(RecordingTest, MissingFilesAreInputErrorsNamingTheFile) {
  for (const std::string name : {"recording.yaml", "poses_odom.txt", "radar/index.txt",
                                 "lidar/000002.bin", "profiles/000000.bin"}) {
    const std::string dir = FreshDir("missing");
    WriteSmallRecording(dir, 5, 3);
    fs::remove(dir + "/" + name);
    ExpectInputErrorNaming([&] { RecordingReader::Open(dir); }, name);
  }
}

TEST(RecordingTest, TruncatedFramesAreInputErrorsNamingTheFile) {
  const std::string dir = FreshDir("truncated");
  WriteSmallRecording(dir, 5, 3);
  const std::string path = dir + "/radar/000001.bin";
  const auto size = fs::file_size(path);
  // Not a whole record: the message says so.
  fs::resize_file(path, size - 3);
  ExpectInputErrorNaming([&] { RecordingReader::Open(dir); }, "radar/000001.bin");
  ExpectInputErrorNaming([&] { RecordingReader::Open(dir); }, "not a multiple");
  // A whole record missing: a count mismatch against index.txt.
  fs::resize_file(path, size - 4 * RadarFields().size());
  ExpectInputErrorNaming([&] { RecordingReader::Open(dir); }, "index.txt says");
}

TEST(RecordingTest, FileChangedAfterOpenIsCaughtOnRead) {
  const std::string dir = FreshDir("changed");
  WriteSmallRecording(dir, 5, 3);
  const RecordingReader reader = RecordingReader::Open(dir);
  const std::string path = dir + "/lidar/000000.bin";
  std::ofstream(path, std::ios::binary | std::ios::app) << "12345678";
  ExpectInputErrorNaming([&] { reader.ReadLidar(0); }, "lidar/000000.bin");
}

TEST(RecordingTest, CountMismatchBetweenHeaderAndPoseFile) {
  const std::string dir = FreshDir("poses_count");
  WriteSmallRecording(dir, 5, 3);
  std::ofstream(dir + "/poses_truth.txt", std::ios::app) << "9 0 0 0 0 0 0 1\n";
  ExpectInputErrorNaming([&] { RecordingReader::Open(dir); }, "poses_truth.txt");
}

TEST(RecordingTest, BadLabelValuesAreInputErrors) {
  // A class id of 7 (no such class) in record 0.
  RadarPoint p;
  std::string bytes = EncodeRadarPoints({p});
  const float bad = 7;
  std::memcpy(&bytes[8 * 4], &bad, 4);
  ExpectInputErrorNaming([&] { DecodeRadarPoints(bytes, RadarFields(), 1, "f.bin"); },
                         "f.bin: record 0: field 'class'");
  const float nan = std::nanf("");
  std::memcpy(&bytes[8 * 4], &nan, 4);
  EXPECT_THROW(DecodeRadarPoints(bytes, RadarFields(), 1, "f.bin"), InputError);
}

TEST(RecordingTest, RadarRecordsWrittenBeforeTheGeometricLabelRead) {
  // The nine fields a recording had before ghost_geometric: it defaults to false.
  const std::vector<FieldSpec> old(RadarFields().begin(), RadarFields().begin() + 9);
  const std::string bytes = EncodeFloats({1, 2, 3, 0.5f, 12, 1, 2, 7, 0});
  const auto points = DecodeRadarPoints(bytes, old, 1, "f.bin");
  ASSERT_EQ(points.size(), 1u);
  EXPECT_TRUE(points[0].is_ghost);
  EXPECT_EQ(points[0].bounces, 2);
  EXPECT_FALSE(points[0].is_geometric_ghost);
  EXPECT_EQ(RadarFields().back().name, "ghost_geometric");
}

TEST(RecordingTest, ReaderMapsFieldsByName) {
  // A real-data layout: x y z only, in another order.
  const std::vector<FieldSpec> fields = {
      {"z", "float32", "m"}, {"x", "float32", "m"}, {"y", "float32", "m"}};
  const std::string bytes = EncodeFloats({3, 1, 2});
  const auto points = DecodeLidarPoints(bytes, fields, 1, "f.bin");
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0], (LidarPoint{1, 2, 3, 0, -1}));
}

TEST(RecordingTest, PoseFileErrorsNameFileAndLine) {
  ExpectInputErrorNaming([] { ParsePoses("0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0\n", "p.txt"); },
                         "p.txt:2");
  ExpectInputErrorNaming([] { ParsePoses("0 0 0 0 0 0 0 2\n", "p.txt"); }, "quaternion");
  ExpectInputErrorNaming([] { ParsePoses("1 0 0 0 0 0 0 1\n0 0 0 0 0 0 0 1\n", "p.txt"); },
                         "earlier");
  EXPECT_EQ(ParsePoses("# t x y z qx qy qz qw\n\n0.5 1 2 3 0 0 0 1\n", "p.txt").size(), 1u);
}

TEST(RecordingTest, HeaderErrorsNameTheKey) {
  const std::string dir = FreshDir("header_err");
  WriteSmallRecording(dir, 1, 1);
  std::string yaml = ReadWholeFile(dir + "/recording.yaml");
  yaml.replace(yaml.find("version: 1"), 10, "version: 9");
  ExpectInputErrorNaming([&] { ParseHeader(yaml, "h.yaml"); }, "key 'version'");
}

TEST(RecordingTest, AnExtrinsicWithoutAUnitQuaternionIsAnErrorNamingFileAndKey) {
  const std::string dir = FreshDir("header_extrinsic");
  WriteSmallRecording(dir, 1, 1);
  std::string yaml = ReadWholeFile(dir + "/recording.yaml");
  const std::string mount = "extrinsic: [0.2, 0, 0.3, 0, 0, 0, 1]";
  ASSERT_NE(yaml.find(mount), std::string::npos) << yaml;
  yaml.replace(yaml.find(mount), mount.size(), "extrinsic: [0.2, 0, 0.3, 0, 0, 0, 2]");
  const std::string error = testing::InputErrorOf([&] { ParseHeader(yaml, "run/recording.yaml"); });
  EXPECT_NE(error.find("run/recording.yaml:"), std::string::npos) << error;
  EXPECT_NE(error.find("key 'streams.radar.extrinsic': expected a unit quaternion"),
            std::string::npos)
      << error;
  // A header without the key reads as the identity mount, as before.
  yaml.erase(yaml.find("extrinsic: [0.2, 0, 0.3, 0, 0, 0, 2]"), mount.size());
  EXPECT_EQ(ParseHeader(yaml, "run/recording.yaml").radar.extrinsic, SensorExtrinsic());
}

}  // namespace
}  // namespace millimap
