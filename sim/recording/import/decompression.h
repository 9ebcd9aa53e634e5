#pragma once
// Decompression for ROS 2 bags, through Debian's libzstd and liblz4: MCAP chunks (compression
// "" none, "zstd": a Zstandard frame, RFC 8878; "lz4": an LZ4 frame, the LZ4 Frame Format 1.6)
// and rosbag2's own zstd file and message compression. And the CRC-32 MCAP checks chunks with.

#include <cstddef>
#include <cstdint>
#include <string>

namespace millimap {

struct Decompressed {
  std::string bytes;
  bool complete = true;  // false: the input ended early (only with allow_partial)
};

// Decompresses `size` bytes at `data` compressed with `compression` ("", "zstd", "lz4") into
// `expected_size` bytes (0: unknown, as in rosbag2's zstd files). InputError naming `where` for
// an unknown compression, corrupt data, or output of the wrong size; with `allow_partial` an
// input that ends early returns what it held (salvage of a truncated chunk).
Decompressed Decompress(const std::string& compression, const char* data, size_t size,
                        uint64_t expected_size, const std::string& where,
                        bool allow_partial = false);

// CRC-32 (ISO-HDLC: reflected polynomial 0xEDB88320, initial and final XOR 0xFFFFFFFF), as MCAP
// uses for its chunk and data CRCs.
uint32_t Crc32(const char* data, size_t size);

}  // namespace millimap
