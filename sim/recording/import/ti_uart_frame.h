#pragma once
// One frame of the TI mmWave SDK demo's UART output stream (the bytes TI's visualiser saves),
// as the SDK's mmw_output.h lays it out, all little-endian:
//
//   magic word      uint16 x 4: 0x0102 0x0304 0x0506 0x0708 (bytes 02 01 04 03 06 05 08 07)
//   version         uint32: major << 24 | minor << 16 | bugfix << 8 | build
//   totalPacketLen  uint32: bytes of the whole frame, magic word and padding included
//   platform        uint32: e.g. 0xA1443, 0xA1642, 0xA1843, 0xA6843
//   frameNumber, timeCpuCycles, numDetectedObj, numTLVs   uint32 each
//   subFrameNumber  uint32, on every platform but the xWR14xx (its demo has no sub-frames)
//   TLVs            uint32 type, uint32 length (of the value, bytes), value
//   padding         to totalPacketLen (the demo pads frames to a multiple of 32 bytes)
//
// TLVs read: 1 detected points (SDK 2.x: uint16 numObj, uint16 xyzQFormat, then per object
// uint16 rangeIdx, int16 dopplerIdx, uint16 peakVal, int16 x, y, z in Q(xyzQFormat) metres;
// SDK 3.x: per object float32 x, y, z (m), velocity (m/s)), 2 range profile (uint16 per range
// bin, Q9), 3 noise profile (the same), 7 detected points' side info (SDK 3.x: int16 snr and
// noise per object, in 0.1 dB). Other TLVs (heat maps, statistics) are skipped and counted.
// Coordinates stay in TI's sensor axes here (x right, y forward, z up); ti_uart_import.h
// converts.

#include <cstdint>
#include <string>
#include <vector>

namespace millimap {

constexpr unsigned char kTiMagicWord[8] = {0x02, 0x01, 0x04, 0x03, 0x06, 0x05, 0x08, 0x07};

struct TiDetectedObject {
  float x = 0, y = 0, z = 0;  // m, TI axes
  float velocity = 0;         // m/s (SDK 3.x), or dopplerIdx (SDK 2.x: times the resolution)
  int doppler_index = 0;      // SDK 2.x only
  int range_index = 0;        // SDK 2.x only
  uint16_t peak_value = 0;    // SDK 2.x only: the detection matrix value
};

struct TiSideInfo {
  float snr_db = 0;    // CFAR cell over its noise estimate, dB
  float noise_db = 0;  // the noise estimate, dB
};

struct TiUartFrame {
  uint64_t offset = 0;  // of the magic word in the capture
  uint32_t version = 0;
  uint32_t total_length = 0;
  uint32_t platform = 0;
  uint32_t frame_number = 0;
  uint32_t time_cpu_cycles = 0;
  uint32_t num_detected = 0;
  uint32_t num_tlvs = 0;
  uint32_t sub_frame = 0;
  bool has_points = false, has_side_info = false;
  std::vector<TiDetectedObject> objects;
  std::vector<TiSideInfo> side_info;
  std::vector<uint16_t> range_profile;  // Q9 log2 units
  std::vector<uint16_t> noise_profile;
  uint32_t skipped_tlvs = 0;
  int SdkMajor() const { return static_cast<int>(version >> 24); }
};

// Bytes of the header, magic word included, for `platform`: 36 on the xWR14xx, else 40.
uint32_t TiHeaderSize(uint32_t platform);
// "xWR1443" for 0xA1443, else the hexadecimal number.
std::string TiPlatformName(uint32_t platform);

// Whether the magic word starts at `offset` of `bytes`.
bool TiMagicAt(const std::string& bytes, uint64_t offset);

// Parses the frame whose magic word is at `offset`. InputError "file: offset N: ..." when the
// frame runs past the end of `bytes` (a capture cut mid-frame), its length is shorter than its
// header, a TLV runs past the frame or holds a size that does not match its object count.
TiUartFrame ParseTiUartFrame(const std::string& bytes, uint64_t offset, const std::string& file);

}  // namespace millimap
