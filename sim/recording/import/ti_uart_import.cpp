#include "sim/recording/import/ti_uart_import.h"

#include <cmath>
#include <cstring>
#include <optional>

#include "sim/core/error.h"
#include "sim/recording/import/ti_uart_frame.h"
#include "sim/recording/range_profile_unit.h"
#include "sim/recording/record_codec.h"
#include "sim/recording/recording_writer.h"

namespace millimap {
namespace {

// The next magic word at or after `from`; bytes.size() when there is none.
uint64_t NextMagic(const std::string& bytes, uint64_t from) {
  while (from + 8 <= bytes.size()) {
    const void* hit = std::memchr(bytes.data() + from, kTiMagicWord[0], bytes.size() - from);
    if (hit == nullptr) break;
    from = static_cast<const char*>(hit) - bytes.data();
    if (TiMagicAt(bytes, from)) return from;
    ++from;
  }
  return bytes.size();
}

// The side info, when present, has one entry per object (checked by the caller).
RadarFrame ToRadarFrame(const TiUartFrame& f, double time, const TiUartImportOptions& options) {
  RadarFrame frame{time, {}};
  const bool sdk2 = f.SdkMajor() < 3;
  for (size_t i = 0; i < f.objects.size(); ++i) {
    const TiDetectedObject& o = f.objects[i];
    RadarPoint p;
    p.x = o.y;  // TI y (forward) -> REP-103 x
    p.y = -o.x;  // TI x (right) -> REP-103 y (left)
    p.z = o.z;
    p.velocity = sdk2 ? static_cast<float>(o.doppler_index * options.velocity_resolution_mps)
                      : o.velocity;
    if (f.has_side_info) p.snr_db = f.side_info[i].snr_db;
    frame.points.push_back(p);
  }
  return frame;
}

RangeProfile ToProfile(const TiUartFrame& f, double time) {
  RangeProfile profile{time, {}, SemanticClass::kOther};
  const double db_per_q9 = 20.0 * std::log10(2.0) / 512.0;
  for (uint16_t q9 : f.range_profile) profile.bins.push_back(static_cast<float>(q9 * db_per_q9));
  return profile;
}

}  // namespace

bool TiUartImportOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (capture.empty()) return fail("key 'capture': expected the UART capture file");
  if (!(frame_period_s > 0)) return fail("key 'frame_period_s': expected a period > 0 s");
  if (!(range_bin_m > 0)) return fail("key 'range_bin_m': expected a bin size > 0 m");
  if (!(velocity_resolution_mps > 0)) {
    return fail("key 'velocity_resolution_mps': expected a resolution > 0 m/s");
  }
  if (range_fft_size < 0) return fail("key 'range_fft_size': expected a size >= 0");
  return true;
}

TiUartImportResult ImportTiUart(const TiUartImportOptions& options, const std::string& out_dir) {
  std::string error;
  RequireInput(options.IsValid(&error), "ti-uart import", error);
  const std::string& file = options.capture;
  const std::string bytes = ReadWholeFile(file);
  TiUartImportResult result;
  uint64_t at = NextMagic(bytes, 0);
  result.skipped_leading_bytes = at;
  RequireInput(at < bytes.size(), file,
               "no frame: the magic word 02 01 04 03 06 05 08 07 does not occur in its " +
                   std::to_string(bytes.size()) + " bytes");

  std::optional<RecordingWriter> writer;
  std::optional<uint32_t> first_number, last_number;
  bool with_snr = false, with_profiles = false;
  while (at < bytes.size()) {
    std::optional<TiUartFrame> frame;
    uint64_t next = 0;
    try {
      frame = ParseTiUartFrame(bytes, at, file);
      next = at + frame->total_length;
      RequireInput(next >= bytes.size() || TiMagicAt(bytes, next), file + ": offset " +
                   std::to_string(next), "expected the magic word of the next frame (the frame "
                   "at offset " + std::to_string(at) + " declares " +
                   std::to_string(frame->total_length) + " bytes)");
      RequireInput(!last_number || frame->frame_number > *last_number,
                   file + ": offset " + std::to_string(at + 20),
                   "frame number " + std::to_string(frame->frame_number) +
                       " does not follow frame " + std::to_string(last_number.value_or(0)));
      const std::string where = file + ": offset " + std::to_string(at);
      RequireInput(!writer || !with_profiles || !frame->range_profile.empty(), where,
                   "frame without the range profile TLV the first frame had");
      RequireInput(!writer || !with_snr || frame->has_side_info, where,
                   "frame without the side-info TLV the first frame had");
      RequireInput(!frame->has_side_info || frame->side_info.size() == frame->objects.size(),
                   where, "side info for " + std::to_string(frame->side_info.size()) +
                              " objects, the points TLV has " +
                              std::to_string(frame->objects.size()));
    } catch (const InputError& e) {
      if (!options.salvage) throw;
      if (result.first_drop.empty()) result.first_drop = e.what();
      ++result.dropped_frames;
      at = NextMagic(bytes, at + 1);
      continue;
    }
    if (!writer) {
      result.sdk_major = frame->SdkMajor();
      result.platform = frame->platform;
      with_snr = frame->has_side_info;
      with_profiles = !frame->range_profile.empty();
      if (with_profiles && options.range_fft_size > 0) {
        RequireInput(frame->range_profile.size() == static_cast<size_t>(options.range_fft_size),
                     file + ": offset " + std::to_string(at),
                     "range profile of " + std::to_string(frame->range_profile.size()) +
                         " bins, the .cfg's range FFT has " +
                         std::to_string(options.range_fft_size));
      }
      RecordingHeader header;
      header.source = "ti-uart import " + file;
      header.scene = "";  // a real run has no scene file: `source` names the capture
      header.mode = "recorded";
      const unsigned v = frame->version;
      header.radar.present = true;
      header.radar.sensor = "TI " + TiPlatformName(frame->platform) + " (mmWave SDK " +
                            std::to_string(v >> 24) + "." + std::to_string((v >> 16) & 0xFF) +
                            "." + std::to_string((v >> 8) & 0xFF) + ")";
      header.radar.config = options.cfg_path;
      header.radar.rate_hz = 1.0 / options.frame_period_s;
      header.radar.fields.assign(RadarFields().begin(), RadarFields().begin() + 4);
      if (with_snr) header.radar.fields.push_back(RadarFields()[4]);
      if (with_profiles) {
        header.profiles = header.radar;
        header.profiles.fields = ProfileFields();
        header.profiles.unit = kRangeProfileUnit;
        header.profiles.bin_size_m = options.range_bin_m;
      }
      writer.emplace(out_dir, header, RecordingWriterOptions{});
      first_number = frame->frame_number;
    }
    const double time = (frame->frame_number - *first_number) * options.frame_period_s;
    writer->WriteRadar(ToRadarFrame(*frame, time, options));
    if (with_profiles) writer->WriteProfile(ToProfile(*frame, time));
    result.skipped_tlvs += frame->skipped_tlvs;
    last_number = frame->frame_number;
    ++result.frames;
    at = next >= bytes.size() ? bytes.size() : next;
  }
  RequireInput(writer.has_value(), file, "no whole frame could be read");
  writer->Finish();
  result.header = writer->header();
  return result;
}

}  // namespace millimap
