// ROS 2 bags (MCAP and SQLite) built byte by byte (ros2_fixtures.h) and imported.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "sim/core/error.h"
#include "sim/recording/import/decompression.h"
#include "sim/recording/import/ros2_bag_source.h"
#include "sim/recording/import/ros_bag_import.h"
#include "sim/recording/recording_reader.h"
#include "tests/sim/recording/import/ros2_fixtures.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

namespace fs = std::filesystem;
using testing::McapWriter;

constexpr uint64_t kT0 = 1700000000ull * 1000000000ull;  // ns
const char* kRadarTopic = "/ti_mmwave/radar_scan_pcl";

std::string RadarMessage(int k) {
  const double stamp = 1700000000.0 + 0.1 * k;
  return testing::RadarCloudCdr(stamp, {{1.0f + k, 0.5f, 0.0f, -0.3f}, {2.0f, -1.0f, 0.1f, 0.2f}});
}

// Schemas and channels (radar 1, odometry 2, tf_static 3).
std::string Declarations() {
  return McapWriter::Schema(1, "sensor_msgs/msg/PointCloud2") +
         McapWriter::Schema(2, "nav_msgs/msg/Odometry") +
         McapWriter::Schema(3, "tf2_msgs/msg/TFMessage") + McapWriter::Channel(1, 1, kRadarTopic) +
         McapWriter::Channel(2, 2, "/odom") + McapWriter::Channel(3, 3, "/tf_static");
}

// Four radar frames and four odometry messages, two per chunk.
std::string Mcap(const std::string& compression, bool summary) {
  McapWriter w;
  w.Add(McapWriter::Header());
  w.Add(Declarations());
  w.Add(McapWriter::Message(3, kT0, testing::StaticTfCdr()));
  for (int chunk = 0; chunk < 2; ++chunk) {
    std::string records;
    for (int k = 2 * chunk; k < 2 * chunk + 2; ++k) {
      const uint64_t t = kT0 + 100000000ull * k;
      records += McapWriter::Message(1, t, RadarMessage(k));
      records += McapWriter::Message(2, t, testing::OdometryCdr(1700000000.0 + 0.1 * k, 0.1 * k));
    }
    w.Add(McapWriter::Chunk(records, compression));
  }
  return w.Finish(summary ? Declarations() : "");
}

RosImportResult ImportMcap(const std::string& path, const std::string& out, bool salvage = false) {
  RosImportOptions options;
  options.salvage = salvage;
  std::unique_ptr<RosBagSource> source = OpenRos2Bag(path, Ros2Storage::kMcap);
  return ImportRosBag(*source, options, out);
}

void ExpectTheFourFrames(const std::string& out) {
  const RecordingReader run = RecordingReader::Open(out);
  ASSERT_EQ(run.num_radar_frames(), 4u);
  EXPECT_NEAR(run.radar_time(3), 0.3, 1e-6);
  const RadarFrame f = run.ReadRadar(2);
  ASSERT_EQ(f.points.size(), 2u);
  EXPECT_FLOAT_EQ(f.points[0].x, 3.0f);
  EXPECT_FLOAT_EQ(f.points[0].velocity, -0.3f);
  EXPECT_FLOAT_EQ(f.points[1].z, 0.1f);
  const std::vector<double> extrinsic{0.1, 0, 0.2, 0, 0, 0, 1};
  EXPECT_EQ(run.header().radar.extrinsic.Numbers(), extrinsic);
  ASSERT_EQ(run.odom_poses().size(), 4u);
  EXPECT_NEAR(run.odom_poses()[3].x, 0.3, 1e-12);
}

TEST(Crc32, StandardCheckValue) {
  EXPECT_EQ(Crc32("123456789", 9), 0xCBF43926u);  // CRC-32/ISO-HDLC check value
}

TEST(Ros2McapImport, EveryCompressionWithAndWithoutSummary) {
  const std::string dir = testing::TestFolder();
  for (const char* compression : {"", "zstd", "lz4"}) {
    for (bool summary : {false, true}) {
      SCOPED_TRACE(std::string(compression) + (summary ? " with summary" : " without summary"));
      const std::string name = dir + "/bag_" + compression + (summary ? "_s" : "") + ".mcap";
      testing::WriteFile(name, Mcap(compression, summary));
      const RosImportResult result = ImportMcap(name, name + ".run");
      EXPECT_EQ(result.chosen.radar, kRadarTopic);
      EXPECT_EQ(result.chosen.odom, "/odom");
      EXPECT_EQ(result.body_frame, "base_link");
      ExpectTheFourFrames(name + ".run");
    }
  }
}

TEST(Ros2McapImport, TruncatedFileIsRefusedOrItsWholeMessagesKept) {
  const std::string dir = testing::TestFolder();
  const std::string bytes = Mcap("zstd", false);
  // Cut inside the second chunk: the first chunk's two frames are whole.
  const std::string path = dir + "/cut.mcap";
  testing::WriteFile(path, bytes.substr(0, bytes.size() - 120));
  try {
    ImportMcap(path, dir + "/a");
    FAIL() << "a truncated MCAP imported";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ": offset "), std::string::npos) << what;
    EXPECT_NE(what.find("truncated"), std::string::npos) << what;
  }
  const RosImportResult result = ImportMcap(path, dir + "/b", true);
  EXPECT_GE(result.dropped_messages, 1u);
  const size_t frames = RecordingReader::Open(dir + "/b").num_radar_frames();
  EXPECT_GE(frames, 2u);
  EXPECT_LT(frames, 4u);
}

TEST(Ros2McapImport, UnknownCompressionAndShortCdrAreRefused) {
  const std::string dir = testing::TestFolder();
  std::string path = dir + "/brotli.mcap";
  testing::WriteFile(path, Mcap("brotli", true));
  try {
    ImportMcap(path, dir + "/a");
    FAIL() << "an unknown compression imported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("compression 'brotli'"), std::string::npos) << e.what();
  }
  McapWriter w;
  w.Add(McapWriter::Header());
  w.Add(Declarations());
  w.Add(McapWriter::Message(1, kT0, RadarMessage(0)));
  w.Add(McapWriter::Message(1, kT0 + 1, std::string("\x00\x01\x00", 3)));
  path = dir + "/short.mcap";
  testing::WriteFile(path, w.Finish(""));
  try {
    ImportMcap(path, dir + "/b");
    FAIL() << "a CDR buffer shorter than its header imported";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("shorter than its 4-byte encapsulation header"), std::string::npos) << what;
    EXPECT_NE(what.find(path + ": offset "), std::string::npos) << what;
  }
  EXPECT_EQ(ImportMcap(path, dir + "/c", true).dropped_messages, 1u);
}

const std::vector<std::tuple<int, std::string, std::string>> kTopics = {
    {1, kRadarTopic, "sensor_msgs/msg/PointCloud2"},
    {2, "/odom", "nav_msgs/msg/Odometry"},
    {3, "/tf_static", "tf2_msgs/msg/TFMessage"}};

// Rows of split file `file` (0 or 1): the static transform first, two radar frames and two
// odometry messages each; every CDR buffer passed through `pack`.
template <typename Pack>
std::vector<testing::SqliteRow> SplitRows(int file, Pack&& pack) {
  std::vector<testing::SqliteRow> rows;
  if (file == 0) rows.push_back({3, static_cast<int64_t>(kT0), pack(testing::StaticTfCdr())});
  for (int k = 2 * file; k < 2 * file + 2; ++k) {
    const int64_t t = static_cast<int64_t>(kT0 + 100000000ull * k);
    rows.push_back({2, t, pack(testing::OdometryCdr(1700000000.0 + 0.1 * k, 0.1 * k))});
    rows.push_back({1, t, pack(RadarMessage(k))});
  }
  return rows;
}

std::string Metadata(const std::string& files, const std::string& mode) {
  return "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n"
         "  relative_file_paths: [" +
         files + "]\n  compression_format: \"" + (mode.empty() ? "" : "zstd") +
         "\"\n  compression_mode: \"" + mode + "\"\n";
}

TEST(Ros2SqliteImport, RosbagZstdMessageAndFileCompression) {
  const std::string dir = testing::TestFolder();
  // MESSAGE: each message's data is one zstd frame.
  fs::create_directories(dir + "/message");
  testing::WriteSqliteBag(dir + "/message/bag_0.db3", kTopics, SplitRows(0, testing::ZstdFrame));
  testing::WriteFile(dir + "/message/metadata.yaml", Metadata("bag_0.db3", "MESSAGE"));
  auto source = OpenRos2Bag(dir + "/message", Ros2Storage::kSqlite);
  EXPECT_EQ(ImportRosBag(*source, {}, dir + "/message_run").header.radar.frames, 2u);
  // FILE: the whole .db3 is one zstd frame.
  fs::create_directories(dir + "/file");
  auto same = [](const std::string& b) { return b; };
  testing::WriteSqliteBag(dir + "/plain.db3", kTopics, SplitRows(0, same));
  std::ifstream in(dir + "/plain.db3", std::ios::binary);
  const std::string plain((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  testing::WriteFile(dir + "/file/bag_0.db3.zstd", testing::ZstdFrame(plain));
  testing::WriteFile(dir + "/file/metadata.yaml", Metadata("bag_0.db3.zstd", "FILE"));
  source = OpenRos2Bag(dir + "/file", Ros2Storage::kSqlite);
  const RosImportResult result = ImportRosBag(*source, {}, dir + "/file_run");
  EXPECT_EQ(result.header.radar.frames, 2u);
  EXPECT_EQ(result.header.poses_odom, 2u);
}

TEST(Ros2SqliteImport, BagFolderWithTwoSplitFiles) {
  const std::string dir = testing::TestFolder();
  auto same = [](const std::string& b) { return b; };
  for (int file = 0; file < 2; ++file) {
    testing::WriteSqliteBag(dir + "/bag_" + std::to_string(file) + ".db3", kTopics,
                            SplitRows(file, same));
  }
  testing::WriteFile(dir + "/metadata.yaml", Metadata("bag_0.db3, bag_1.db3", ""));
  std::unique_ptr<RosBagSource> source = OpenRos2Bag(dir, Ros2Storage::kSqlite);
  const RosImportResult result = ImportRosBag(*source, {}, dir + "/run");
  EXPECT_EQ(result.header.source, "ros2 sqlite import " + dir);
  ExpectTheFourFrames(dir + "/run");
  // The folder's storage is not MCAP.
  EXPECT_THROW(OpenRos2Bag(dir, Ros2Storage::kMcap), InputError);
  // A file that is not a database.
  testing::WriteFile(dir + "/junk.db3", "not a database at all, not even close to one");
  try {
    OpenRos2Bag(dir + "/junk.db3", Ros2Storage::kSqlite)->Topics();
    FAIL() << "junk read as a database";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("junk.db3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace millimap
