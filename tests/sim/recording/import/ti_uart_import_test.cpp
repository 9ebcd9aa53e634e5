// TI mmWave demo UART captures, built byte by byte from the SDK's mmw_output.h layout.

#include "sim/recording/import/ti_uart_import.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "sim/core/error.h"
#include "sim/recording/range_profile_unit.h"
#include "sim/recording/recording_reader.h"
#include "tests/support/test_folder.h"

namespace millimap {
namespace {

void PutU32(std::string& b, uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
void PutU16(std::string& b, uint16_t v) {
  b.push_back(static_cast<char>(v & 0xFF));
  b.push_back(static_cast<char>(v >> 8));
}
void PutF32(std::string& b, float f) {
  uint32_t v;
  std::memcpy(&v, &f, 4);
  PutU32(b, v);
}

struct Tlv {
  uint32_t type;
  std::string value;
};

// One frame: magic, header (subFrameNumber except on the xWR1443), TLVs, padding to 32 bytes.
std::string Frame(uint32_t version, uint32_t platform, uint32_t number, uint32_t objects,
                  const std::vector<Tlv>& tlvs) {
  std::string body;
  for (const Tlv& t : tlvs) {
    PutU32(body, t.type);
    PutU32(body, static_cast<uint32_t>(t.value.size()));
    body += t.value;
  }
  const uint32_t header = (platform & 0xFFFF) == 0x1443 ? 36 : 40;
  uint32_t total = header + static_cast<uint32_t>(body.size());
  total = (total + 31) / 32 * 32;
  std::string f("\x02\x01\x04\x03\x06\x05\x08\x07", 8);
  PutU32(f, version);
  PutU32(f, total);
  PutU32(f, platform);
  PutU32(f, number);
  PutU32(f, 123456);  // timeCpuCycles
  PutU32(f, objects);
  PutU32(f, static_cast<uint32_t>(tlvs.size()));
  if (header == 40) PutU32(f, 0);
  f += body;
  f.resize(total, '\0');
  return f;
}

constexpr uint32_t kSdk3 = 0x03050000, kSdk2 = 0x02010004;
constexpr uint32_t kXwr1843 = 0xA1843, kXwr1443 = 0xA1443;

// SDK 3.x: two points (TI axes) with side info and a 4-bin range profile.
std::string Sdk3Frame(uint32_t number) {
  std::string points, side, profile;
  for (float v : {1.0f, 2.0f, 0.5f, -0.75f}) PutF32(points, v);  // x right, y forward, z, v
  for (float v : {-0.5f, 4.0f, 0.0f, 0.25f}) PutF32(points, v);
  PutU16(side, 153);  // 15.3 dB
  PutU16(side, 200);
  PutU16(side, static_cast<uint16_t>(-20));  // -2.0 dB
  PutU16(side, 210);
  for (uint16_t q9 : {512, 1024, 0, 7680}) PutU16(profile, q9);
  return Frame(kSdk3, kXwr1843, number, 2,
               {{1, points}, {7, side}, {2, profile}, {6, std::string(24, '\0')}});
}

std::string WriteCapture(const std::string& dir, const std::string& bytes) {
  const std::string path = dir + "/capture.dat";
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

TiUartImportOptions Options(const std::string& capture) {
  TiUartImportOptions o;
  o.capture = capture;
  o.frame_period_s = 0.1;
  o.range_bin_m = 0.05;
  o.velocity_resolution_mps = 0.125;
  return o;
}

TEST(TiUartImport, Sdk3PointsSideInfoAndProfileFollowTheContract) {
  const std::string dir = testing::TestFolder();
  // Junk before the first frame (a capture started mid-stream), then frames 10, 11 and 13.
  const std::string capture = WriteCapture(
      dir, std::string("\x07\x99junk", 6) + Sdk3Frame(10) + Sdk3Frame(11) + Sdk3Frame(13));
  const TiUartImportResult result = ImportTiUart(Options(capture), dir + "/run");
  EXPECT_EQ(result.frames, 3u);
  EXPECT_EQ(result.skipped_leading_bytes, 6u);
  EXPECT_EQ(result.skipped_tlvs, 3u);  // the statistics TLV of each frame
  EXPECT_EQ(result.sdk_major, 3);
  const RecordingReader run = RecordingReader::Open(dir + "/run");
  ASSERT_EQ(run.num_radar_frames(), 3u);
  EXPECT_DOUBLE_EQ(run.radar_time(2), 0.3);  // frame numbers 10 -> 13 at 0.1 s
  const RadarFrame f = run.ReadRadar(0);
  ASSERT_EQ(f.points.size(), 2u);
  // TI (x right 1, y forward 2, z 0.5) -> REP-103 (2, -1, 0.5).
  EXPECT_FLOAT_EQ(f.points[0].x, 2.0f);
  EXPECT_FLOAT_EQ(f.points[0].y, -1.0f);
  EXPECT_FLOAT_EQ(f.points[0].z, 0.5f);
  EXPECT_FLOAT_EQ(f.points[0].velocity, -0.75f);
  EXPECT_FLOAT_EQ(f.points[0].snr_db, 15.3f);
  EXPECT_FLOAT_EQ(f.points[1].y, 0.5f);
  EXPECT_FLOAT_EQ(f.points[1].snr_db, -2.0f);
  ASSERT_EQ(run.num_profiles(), 3u);
  EXPECT_EQ(run.header().profiles.unit, kRangeProfileUnit);
  EXPECT_DOUBLE_EQ(run.header().profiles.bin_size_m, 0.05);
  const RangeProfile p = run.ReadProfile(1);
  ASSERT_EQ(p.bins.size(), 4u);
  const double db_per_log2 = 20 * std::log10(2.0);  // Q9 512 = one log2 unit
  EXPECT_NEAR(p.bins[0], db_per_log2, 1e-5);
  EXPECT_NEAR(p.bins[1], 2 * db_per_log2, 1e-5);
  EXPECT_NEAR(p.bins[3], 15 * db_per_log2, 1e-4);
  EXPECT_NE(run.header().radar.sensor.find("xWR1843"), std::string::npos);
}

TEST(TiUartImport, Sdk2QFormatPointsOnTheXwr1443HaveNoSnr) {
  const std::string dir = testing::TestFolder();
  std::string points;
  PutU16(points, 1);                           // numObj
  PutU16(points, 7);                           // xyzQFormat: value / 128 m
  PutU16(points, 40);                          // rangeIdx
  PutU16(points, static_cast<uint16_t>(-3));   // dopplerIdx
  PutU16(points, 5000);                        // peakVal
  PutU16(points, static_cast<uint16_t>(-64));  // x = -0.5 m (TI: left)
  PutU16(points, 256);                         // y = 2 m forward
  PutU16(points, 32);                          // z = 0.25 m
  const std::string capture = WriteCapture(dir, Frame(kSdk2, kXwr1443, 1, 1, {{1, points}}) +
                                                    Frame(kSdk2, kXwr1443, 2, 1, {{1, points}}));
  const TiUartImportResult result = ImportTiUart(Options(capture), dir + "/run");
  EXPECT_EQ(result.frames, 2u);
  const RecordingReader run = RecordingReader::Open(dir + "/run");
  const RadarFrame f = run.ReadRadar(1);
  ASSERT_EQ(f.points.size(), 1u);
  EXPECT_FLOAT_EQ(f.points[0].x, 2.0f);
  EXPECT_FLOAT_EQ(f.points[0].y, 0.5f);
  EXPECT_FLOAT_EQ(f.points[0].z, 0.25f);
  EXPECT_FLOAT_EQ(f.points[0].velocity, -0.375f);  // -3 bins x 0.125 m/s
  for (const FieldSpec& field : run.header().radar.fields) EXPECT_NE(field.name, "snr_db");
  EXPECT_FALSE(run.header().profiles.present);
}

TEST(TiUartImport, CutMidFrameIsRefusedOrSalvaged) {
  const std::string dir = testing::TestFolder();
  const std::string whole = Sdk3Frame(1) + Sdk3Frame(2);
  const std::string capture = WriteCapture(dir, whole + Sdk3Frame(3).substr(0, 50));
  try {
    ImportTiUart(Options(capture), dir + "/run");
    FAIL() << "a capture cut mid-frame imported";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(capture + ": offset " + std::to_string(whole.size())), std::string::npos)
        << what;
    EXPECT_NE(what.find("cut mid-frame"), std::string::npos) << what;
  }
  TiUartImportOptions salvage = Options(capture);
  salvage.salvage = true;
  const TiUartImportResult result = ImportTiUart(salvage, dir + "/salvaged");
  EXPECT_EQ(result.frames, 2u);
  EXPECT_EQ(result.dropped_frames, 1u);
  EXPECT_EQ(RecordingReader::Open(dir + "/salvaged").num_radar_frames(), 2u);
}

TEST(TiUartImport, OverlongTlvAndFrameNumbersGoingBackAreRefused) {
  const std::string dir = testing::TestFolder();
  std::string bad = Sdk3Frame(1);
  // The first TLV's length (after the 40-byte header and its type) made to overrun the frame.
  const uint32_t huge = 4000;
  std::memcpy(&bad[44], &huge, 4);
  std::string capture = WriteCapture(dir, bad);
  EXPECT_THROW(ImportTiUart(Options(capture), dir + "/a"), InputError);
  capture = WriteCapture(dir, Sdk3Frame(5) + Sdk3Frame(4));
  try {
    ImportTiUart(Options(capture), dir + "/b");
    FAIL() << "frame numbers going back imported";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame number 4"), std::string::npos) << e.what();
  }
  TiUartImportOptions salvage = Options(capture);
  salvage.salvage = true;
  EXPECT_EQ(ImportTiUart(salvage, dir + "/c").dropped_frames, 1u);
}

TEST(TiUartImport, CaptureWithoutMagicWordIsRefused) {
  const std::string dir = testing::TestFolder();
  const std::string capture = WriteCapture(dir, std::string(100, 'x'));
  EXPECT_THROW(ImportTiUart(Options(capture), dir + "/run"), InputError);
}

}  // namespace
}  // namespace millimap
