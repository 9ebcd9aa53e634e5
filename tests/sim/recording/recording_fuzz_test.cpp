// Seeded fuzzing of the Recording reader: thousands of random mutations and truncations of the
// files of a valid recording must give an InputError or a successful read, never a crash, a
// hang or another exception type. Run it under -DMILLIMAP_SANITIZE=ON to catch memory errors.

#include <gtest/gtest.h>

#include <filesystem>
#include <algorithm>
#include <fstream>
#include <typeinfo>

#include "sim/core/error.h"
#include "sim/recording/pose_file.h"
#include "sim/recording/record_codec.h"
#include "sim/recording/recording_header.h"
#include "sim/recording/recording_reader.h"
#include "sim/recording/stream_index.h"
#include "tests/sim/recording/recording_test_util.h"

namespace millimap {
namespace {

using testing_util::FreshDir;

// One random edit of `bytes`: flip, insert, delete, truncate, or splice in a tricky token.
std::string Mutate(std::string bytes, Random& random) {
  static const char* tokens[] = {"nan",  "-1",   "1e309",      "-0",   "99999999999999999999",
                                 "\n",   ":",    "[",          "{",    "}",
                                 "- ",   "'",    "\"",         "#",    " ",
                                 "\t",   "0x10", "4294967296", "1e15", "16777216",
                                 "true", "~",    "&a",         "*a"};
  const int edits = random.UniformInt(1, 4);
  for (int e = 0; e < edits; ++e) {
    const size_t pos =
        bytes.empty() ? 0 : static_cast<size_t>(random.UniformInt(0, int(bytes.size()) - 1));
    switch (random.UniformInt(0, 5)) {
      case 0:  // flip bits of one byte
        if (!bytes.empty())
          bytes[pos] = static_cast<char>(bytes[pos] ^ (1 << random.UniformInt(0, 7)));
        break;
      case 1:  // random byte
        if (!bytes.empty()) bytes[pos] = static_cast<char>(random.UniformInt(0, 255));
        break;
      case 2:  // insert a random byte
        bytes.insert(bytes.begin() + pos, static_cast<char>(random.UniformInt(0, 255)));
        break;
      case 3:  // delete a run
        if (!bytes.empty()) bytes.erase(pos, static_cast<size_t>(random.UniformInt(1, 8)));
        break;
      case 4:  // truncate
        bytes.resize(pos);
        break;
      default:  // splice a token
        bytes.insert(pos, tokens[random.UniformInt(0, int(std::size(tokens)) - 1)]);
        break;
    }
  }
  return bytes;
}

// Runs `f`; fails the test on anything but success or InputError.
template <typename F>
void ExpectInputErrorOrSuccess(F&& f, const std::string& context) {
  try {
    f();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    FAIL() << context << ": unexpected exception " << typeid(e).name() << ": " << e.what();
  }
}

void ReadEverything(const RecordingReader& r) {
  for (size_t i = 0; i < r.num_radar_frames(); ++i) r.ReadRadar(i);
  for (size_t i = 0; i < r.num_lidar_scans(); ++i) r.ReadLidar(i);
  for (size_t i = 0; i < r.num_profiles(); ++i) r.ReadProfile(i);
}

TEST(RecordingFuzzTest, MutatedTextParsersGiveInputErrorsOnly) {
  const std::string dir = FreshDir("fuzz_text");
  testing_util::WriteSmallRecording(dir, 11, 3);
  const std::string header = ReadWholeFile(dir + "/recording.yaml");
  const std::string poses = ReadWholeFile(dir + "/poses_truth.txt");
  const std::string index = ReadWholeFile(dir + "/profiles/index.txt");
  Random random(2024);
  for (int i = 0; i < 1000; ++i) {
    const std::string h = Mutate(header, random);
    ExpectInputErrorOrSuccess([&] { ParseHeader(h, "h.yaml"); }, "header " + std::to_string(i));
    const std::string p = Mutate(poses, random);
    ExpectInputErrorOrSuccess([&] { ParsePoses(p, "p.txt", 3); }, "poses " + std::to_string(i));
    const std::string x = Mutate(index, random);
    ExpectInputErrorOrSuccess([&] { ParseIndex(x, "i.txt", true, 3, true); },
                              "index " + std::to_string(i));
  }
}

TEST(RecordingFuzzTest, MutatedFrameBytesGiveInputErrorsOnly) {
  Random random(77);
  const RadarFrame frame = testing_util::MakeRadarFrame(random, 0, 10);
  const std::string bytes = EncodeRadarPoints(frame.points);
  for (int i = 0; i < 3000; ++i) {
    const std::string b = Mutate(bytes, random);
    const size_t claimed = static_cast<size_t>(random.UniformInt(0, 12));
    ExpectInputErrorOrSuccess([&] { DecodeRadarPoints(b, RadarFields(), claimed, "r.bin"); },
                              "radar " + std::to_string(i));
    ExpectInputErrorOrSuccess([&] { DecodeLidarPoints(b, LidarFields(), claimed, "l.bin"); },
                              "lidar " + std::to_string(i));
  }
}

// Mutates one file of a valid recording at a time, `iterations` times, and reads it all.
void FuzzRecordingDirectory(int iterations, uint64_t seed) {
  const std::string dir = FreshDir("fuzz_dir" + std::to_string(seed));
  testing_util::WriteSmallRecording(dir, 12, 3);
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());  // directory order is not deterministic
  Random random(seed);
  int successes = 0, errors = 0;
  for (int i = 0; i < iterations; ++i) {
    const std::string& file = files[random.UniformInt(0, int(files.size()) - 1)];
    const std::string original = ReadWholeFile(file);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << Mutate(original, random);
    try {
      ReadEverything(RecordingReader::Open(dir));
      ++successes;
    } catch (const InputError&) {
      ++errors;
    } catch (const std::exception& e) {
      ADD_FAILURE() << file << " mutation " << i << ": " << typeid(e).name() << ": " << e.what();
    }
    std::ofstream(file, std::ios::binary | std::ios::trunc) << original;
  }
  // Most mutations must be caught; some (a changed float value) are valid data.
  EXPECT_GT(errors, iterations / 3);
  EXPECT_GT(successes, 0);
  EXPECT_NO_THROW(ReadEverything(RecordingReader::Open(dir)));
}

TEST(RecordingFuzzTest, MutatedRecordingDirectoryGivesInputErrorsOnly) {
  FuzzRecordingDirectory(200, 5);
}

// Tens of seconds: ctest label "slow".
TEST(RecordingFuzzTest, SlowMutatedRecordingDirectoryGivesInputErrorsOnly) {
  FuzzRecordingDirectory(2000, 6);
}

}  // namespace
}  // namespace millimap
