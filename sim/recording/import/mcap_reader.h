#pragma once
// A reader of MCAP files (the MCAP specification, mcap.dev/spec, format version 0), the default
// storage of ROS 2 bags since Iron. The file is the magic 0x89 "MCAP0\r\n", records (uint8
// opcode, uint64 length, content; integers little-endian, strings uint32 length + UTF-8), and
// the magic again. The data section is read in file order, which is all a reader needs: the
// Schema and Channel records precede the Messages that use them, loose or inside Chunks
// (compression "", "zstd" or "lz4", CRC-32 checked when non-zero). The summary section, when
// there is one, only repeats and indexes these, so files with and without one read alike.
//
// Refused with an InputError naming the file and offset: a file without the magic, a record
// that runs past the end of the file or a file that ends without its Footer (truncated), an
// unknown chunk compression, a chunk whose CRC or size does not match, a message on a channel
// no Channel record declared. With `salvage`, a truncated file yields the whole messages before
// the cut (a truncated chunk is decompressed as far as it goes) and a bad chunk is skipped;
// each dropped record is counted.

#include <cstdint>
#include <fstream>
#include <functional>
#include <map>
#include <string>

namespace millimap {

struct McapSchema {
  uint16_t id = 0;
  std::string name;      // e.g. "sensor_msgs/msg/PointCloud2"
  std::string encoding;  // e.g. "ros2msg"
};

struct McapChannel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;  // "cdr" for ROS 2
};

struct McapMessage {
  uint16_t channel_id = 0;
  uint64_t log_time = 0;  // ns
  std::string where;      // "file: offset N" (chunked: the chunk's offset and the record's)
  std::string data;
};

struct McapScanStats {
  uint64_t dropped_records = 0;
  std::string first_drop;
};

class McapReader {
 public:
  // Opens `path` and checks the leading magic; InputError naming it otherwise.
  explicit McapReader(const std::string& path);

  // Reads the data section in file order: every Schema and Channel, and each Message to
  // `on_message` until it returns false.
  McapScanStats Scan(bool salvage, const std::function<bool(const McapMessage&)>& on_message);

  const std::map<uint16_t, McapSchema>& schemas() const { return schemas_; }
  const std::map<uint16_t, McapChannel>& channels() const { return channels_; }
  const std::string& path() const { return path_; }

 private:
  // Parses the records in `bytes` (a chunk's); false when `on_message` asked to stop.
  bool ParseRecords(const std::string& bytes, uint64_t chunk_offset, bool partial,
                    const std::function<bool(const McapMessage&)>& on_message);
  // One record's content; false when `on_message` asked to stop.
  bool HandleRecord(uint8_t opcode, const std::string& content, const std::string& where,
                    bool salvage,
                    const std::function<bool(const McapMessage&)>& on_message);
  bool ReadChunk(const std::string& content, uint64_t offset, bool salvage, bool truncated,
                 const std::function<bool(const McapMessage&)>& on_message);

  std::string path_;
  std::ifstream in_;
  uint64_t size_ = 0;
  std::map<uint16_t, McapSchema> schemas_;
  std::map<uint16_t, McapChannel> channels_;
  McapScanStats stats_;
};

}  // namespace millimap
