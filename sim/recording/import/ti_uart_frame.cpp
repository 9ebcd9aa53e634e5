#include "sim/recording/import/ti_uart_frame.h"

#include <cstring>

#include "sim/core/error.h"

namespace millimap {
namespace {

enum TiTlvType : uint32_t {
  kDetectedPoints = 1,
  kRangeProfile = 2,
  kNoiseProfile = 3,
  kSideInfo = 7,
};

// Little-endian reads at absolute offsets (bounds checked by the caller).
uint32_t U32(const std::string& b, uint64_t at) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}
uint16_t U16(const std::string& b, uint64_t at) {
  return static_cast<uint16_t>(static_cast<unsigned char>(b[at]) |
                               (static_cast<unsigned char>(b[at + 1]) << 8));
}
int16_t I16(const std::string& b, uint64_t at) { return static_cast<int16_t>(U16(b, at)); }
float F32(const std::string& b, uint64_t at) {
  const uint32_t bits = U32(b, at);
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

std::string At(const std::string& file, uint64_t offset) {
  return file + ": offset " + std::to_string(offset);
}

void ReadPoints(const std::string& b, uint64_t at, uint32_t length, TiUartFrame* frame,
                const std::string& file) {
  frame->has_points = true;
  if (frame->SdkMajor() < 3) {
    RequireInput(length >= 4, At(file, at),
                 "detected-points TLV shorter than its 4-byte descriptor");
    const uint16_t n = U16(b, at);
    const int q = U16(b, at + 2);
    RequireInput(length == 4 + 12u * n, At(file, at),
                 "detected-points TLV of " + std::to_string(length) + " bytes, expected 4 + 12 x " +
                     std::to_string(n) + " objects (SDK 2.x layout)");
    RequireInput(q < 16, At(file, at + 2), "xyzQFormat " + std::to_string(q) + ", expected < 16");
    const float scale = 1.0f / static_cast<float>(1 << q);
    for (uint32_t i = 0; i < n; ++i) {
      const uint64_t o = at + 4 + 12u * i;
      TiDetectedObject obj;
      obj.range_index = U16(b, o);
      obj.doppler_index = I16(b, o + 2);
      obj.peak_value = U16(b, o + 4);
      obj.x = I16(b, o + 6) * scale;
      obj.y = I16(b, o + 8) * scale;
      obj.z = I16(b, o + 10) * scale;
      frame->objects.push_back(obj);
    }
    return;
  }
  RequireInput(length == 16u * frame->num_detected, At(file, at),
               "detected-points TLV of " + std::to_string(length) + " bytes, expected 16 x " +
                   std::to_string(frame->num_detected) + " objects (SDK 3.x layout)");
  for (uint32_t i = 0; i < frame->num_detected; ++i) {
    const uint64_t o = at + 16u * i;
    TiDetectedObject obj;
    obj.x = F32(b, o);
    obj.y = F32(b, o + 4);
    obj.z = F32(b, o + 8);
    obj.velocity = F32(b, o + 12);
    frame->objects.push_back(obj);
  }
}

void ReadSideInfo(const std::string& b, uint64_t at, uint32_t length, TiUartFrame* frame,
                  const std::string& file) {
  RequireInput(length == 4u * frame->num_detected, At(file, at),
               "side-info TLV of " + std::to_string(length) + " bytes, expected 4 x " +
                   std::to_string(frame->num_detected) + " objects");
  frame->has_side_info = true;
  for (uint32_t i = 0; i < frame->num_detected; ++i) {
    frame->side_info.push_back({I16(b, at + 4u * i) / 10.0f, I16(b, at + 4u * i + 2) / 10.0f});
  }
}

std::vector<uint16_t> ReadProfile(const std::string& b, uint64_t at, uint32_t length,
                                  const std::string& file) {
  RequireInput(length % 2 == 0, At(file, at),
               "profile TLV of " + std::to_string(length) + " bytes, expected uint16 per bin");
  std::vector<uint16_t> bins(length / 2);
  for (size_t i = 0; i < bins.size(); ++i) bins[i] = U16(b, at + 2 * i);
  return bins;
}

}  // namespace

uint32_t TiHeaderSize(uint32_t platform) { return (platform & 0xFFFF) == 0x1443 ? 36 : 40; }

std::string TiPlatformName(uint32_t platform) {
  char name[32];
  if ((platform & 0xFFF00000u) == 0 && (platform & 0xF0000) == 0xA0000) {
    std::snprintf(name, sizeof(name), "xWR%04x", platform & 0xFFFF);
  } else {
    std::snprintf(name, sizeof(name), "platform 0x%x", platform);
  }
  return name;
}

bool TiMagicAt(const std::string& bytes, uint64_t offset) {
  return offset + 8 <= bytes.size() && std::memcmp(bytes.data() + offset, kTiMagicWord, 8) == 0;
}

TiUartFrame ParseTiUartFrame(const std::string& b, uint64_t offset, const std::string& file) {
  TiUartFrame f;
  f.offset = offset;
  const uint64_t size = b.size();
  RequireInput(offset + 20 <= size, At(file, offset),
               "capture ends inside a frame header (cut mid-frame)");
  f.version = U32(b, offset + 8);
  f.total_length = U32(b, offset + 12);
  f.platform = U32(b, offset + 16);
  const uint32_t header = TiHeaderSize(f.platform);
  RequireInput(f.total_length >= header, At(file, offset + 12),
               "totalPacketLen " + std::to_string(f.total_length) + " is shorter than the " +
                   std::to_string(header) + "-byte header");
  RequireInput(offset + f.total_length <= size, At(file, offset),
               "frame of " + std::to_string(f.total_length) + " bytes, only " +
                   std::to_string(size - offset) + " left in the capture (cut mid-frame)");
  f.frame_number = U32(b, offset + 20);
  f.time_cpu_cycles = U32(b, offset + 24);
  f.num_detected = U32(b, offset + 28);
  f.num_tlvs = U32(b, offset + 32);
  if (header == 40) f.sub_frame = U32(b, offset + 36);
  const uint64_t end = offset + f.total_length;
  uint64_t at = offset + header;
  for (uint32_t t = 0; t < f.num_tlvs; ++t) {
    RequireInput(at + 8 <= end, At(file, at),
                 "TLV " + std::to_string(t + 1) + " of " + std::to_string(f.num_tlvs) +
                     " starts beyond the frame's end at offset " + std::to_string(end));
    const uint32_t type = U32(b, at);
    const uint32_t length = U32(b, at + 4);
    const uint64_t value = at + 8;
    RequireInput(value + length <= end, At(file, at),
                 "TLV type " + std::to_string(type) + " of " + std::to_string(length) +
                     " bytes runs past the frame's end at offset " + std::to_string(end));
    switch (type) {
      case kDetectedPoints: ReadPoints(b, value, length, &f, file); break;
      case kRangeProfile: f.range_profile = ReadProfile(b, value, length, file); break;
      case kNoiseProfile: f.noise_profile = ReadProfile(b, value, length, file); break;
      case kSideInfo: ReadSideInfo(b, value, length, &f, file); break;
      default: ++f.skipped_tlvs;
    }
    at = value + length;
  }
  return f;
}

}  // namespace millimap
