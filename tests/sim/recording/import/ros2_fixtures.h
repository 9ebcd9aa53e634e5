#pragma once
// ROS 2 bag fixtures built byte by byte from the published formats, for the importer tests:
// CDR (XCDR1, little-endian, alignment counted after the 4-byte encapsulation header), MCAP
// records (mcap.dev/spec) and rosbag2's SQLite tables.

#include <lz4frame.h>
#include <sqlite3.h>
#include <zstd.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "sim/recording/import/decompression.h"

namespace millimap::testing {

// A CDR_LE buffer: representation id 0x0001, options 0.
class CdrWriter {
 public:
  CdrWriter() : b_("\x00\x01\x00\x00", 4) {}
  void U8(uint8_t v) { b_.push_back(static_cast<char>(v)); }
  void U32(uint32_t v) { Raw(&v, 4); }
  void I32(int32_t v) { Raw(&v, 4); }
  void F32(float v) { Raw(&v, 4); }
  void F64(double v) { Raw(&v, 8); }
  void String(const std::string& s) {
    U32(static_cast<uint32_t>(s.size() + 1));
    b_ += s;
    b_.push_back('\0');
  }
  void Bytes(const std::string& s) {
    U32(static_cast<uint32_t>(s.size()));
    b_ += s;
  }
  void Header(double stamp, const std::string& frame) {
    I32(static_cast<int32_t>(stamp));
    U32(static_cast<uint32_t>((stamp - static_cast<int32_t>(stamp)) * 1e9 + 0.5));
    String(frame);
  }
  const std::string& bytes() const { return b_; }

 private:
  void Raw(const void* p, size_t size) {  // little-endian host assumed (x86-64, aarch64)
    while ((b_.size() - 4) % size != 0) b_.push_back('\0');
    b_.append(static_cast<const char*>(p), size);
  }
  std::string b_;
};

// sensor_msgs/msg/PointCloud2 with float32 fields x, y, z, velocity, one row.
inline std::string RadarCloudCdr(double stamp, const std::vector<std::vector<float>>& points) {
  CdrWriter w;
  w.Header(stamp, "radar");
  w.U32(1);
  w.U32(static_cast<uint32_t>(points.size()));
  const char* names[] = {"x", "y", "z", "velocity"};
  w.U32(4);
  for (uint32_t i = 0; i < 4; ++i) {
    w.String(names[i]);
    w.U32(4 * i);
    w.U8(7);  // FLOAT32
    w.U32(1);
  }
  w.U8(0);  // is_bigendian
  w.U32(16);
  w.U32(16 * static_cast<uint32_t>(points.size()));
  std::string data;
  for (const auto& p : points) data.append(reinterpret_cast<const char*>(p.data()), 16);
  w.Bytes(data);
  w.U8(1);  // is_dense
  return w.bytes();
}

// nav_msgs/msg/Odometry: odom -> base_link at (x, 0, 0), no rotation.
inline std::string OdometryCdr(double stamp, double x) {
  CdrWriter w;
  w.Header(stamp, "odom");
  w.String("base_link");
  for (double v : {x, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0}) w.F64(v);
  for (int i = 0; i < 36; ++i) w.F64(0);
  for (int i = 0; i < 6; ++i) w.F64(0);
  for (int i = 0; i < 36; ++i) w.F64(0);
  return w.bytes();
}

// tf2_msgs/msg/TFMessage: base_link -> radar at (0.1, 0, 0.2).
inline std::string StaticTfCdr() {
  CdrWriter w;
  w.U32(1);
  w.Header(0, "base_link");
  w.String("radar");
  for (double v : {0.1, 0.0, 0.2, 0.0, 0.0, 0.0, 1.0}) w.F64(v);
  return w.bytes();
}

// One zstd frame of `bytes` (as rosbag2's zstd compressor writes files and messages).
inline std::string ZstdFrame(const std::string& bytes) {
  std::string out(ZSTD_compressBound(bytes.size()), '\0');
  out.resize(ZSTD_compress(out.data(), out.size(), bytes.data(), bytes.size(), 3));
  return out;
}

// MCAP records.
class McapWriter {
 public:
  McapWriter() { out_ = Magic(); }
  static std::string Magic() { return std::string("\x89MCAP0\r\n", 8); }
  static void U16(std::string& b, uint16_t v) { b.append(reinterpret_cast<const char*>(&v), 2); }
  static void U32(std::string& b, uint32_t v) { b.append(reinterpret_cast<const char*>(&v), 4); }
  static void U64(std::string& b, uint64_t v) { b.append(reinterpret_cast<const char*>(&v), 8); }
  static void Str(std::string& b, const std::string& s) {
    U32(b, static_cast<uint32_t>(s.size()));
    b += s;
  }
  static std::string Record(uint8_t opcode, const std::string& content) {
    std::string r(1, static_cast<char>(opcode));
    U64(r, content.size());
    return r + content;
  }
  static std::string Header() {
    std::string c;
    Str(c, "ros2");
    Str(c, "millimap test");
    return Record(0x01, c);
  }
  static std::string Schema(uint16_t id, const std::string& name) {
    std::string c;
    U16(c, id);
    Str(c, name);
    Str(c, "ros2msg");
    Str(c, "");  // data (uint32 length prefix)
    return Record(0x03, c);
  }
  static std::string Channel(uint16_t id, uint16_t schema, const std::string& topic) {
    std::string c;
    U16(c, id);
    U16(c, schema);
    Str(c, topic);
    Str(c, "cdr");
    U32(c, 0);  // empty metadata map
    return Record(0x04, c);
  }
  static std::string Message(uint16_t channel, uint64_t log_time_ns, const std::string& data) {
    std::string c;
    U16(c, channel);
    U32(c, 0);
    U64(c, log_time_ns);
    U64(c, log_time_ns);
    return Record(0x05, c + data);
  }
  // CRC-32/ISO-HDLC (the library's, checked against the standard's check value in the tests).
  static uint32_t Crc(const std::string& s) { return Crc32(s.data(), s.size()); }
  // A Chunk of `records` compressed with `compression` ("", "zstd", "lz4" or any name).
  static std::string Chunk(const std::string& records, const std::string& compression) {
    std::string packed = records;
    if (compression == "zstd") {
      packed = ZstdFrame(records);
    } else if (compression == "lz4") {
      packed.resize(LZ4F_compressFrameBound(records.size(), nullptr));
      packed.resize(LZ4F_compressFrame(packed.data(), packed.size(), records.data(),
                                       records.size(), nullptr));
    }
    std::string c;
    U64(c, 0);
    U64(c, 0);
    U64(c, records.size());
    U32(c, Crc(records));
    Str(c, compression);
    U64(c, packed.size());
    return Record(0x06, c + packed);
  }
  void Add(const std::string& record) { out_ += record; }
  // DataEnd, an optional summary (the schemas and channels again), Footer, magic.
  std::string Finish(const std::string& summary) {
    std::string data_end;
    U32(data_end, 0);
    out_ += Record(0x0F, data_end);
    const uint64_t summary_start = summary.empty() ? 0 : out_.size();
    out_ += summary;
    std::string footer;
    U64(footer, summary_start);
    U64(footer, 0);
    U32(footer, 0);
    out_ += Record(0x02, footer);
    return out_ + Magic();
  }

 private:
  std::string out_;
};

inline void WriteFile(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// A rosbag2 SQLite file with `topics` (id, name, type) and `messages` (topic id, ns, data).
struct SqliteRow {
  int topic_id;
  int64_t timestamp_ns;
  std::string data;
};
inline void WriteSqliteBag(const std::string& path,
                           const std::vector<std::tuple<int, std::string, std::string>>& topics,
                           const std::vector<SqliteRow>& rows) {
  sqlite3* db = nullptr;
  sqlite3_open(path.c_str(), &db);
  sqlite3_exec(db,
               "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT "
               "NULL, serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
               "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, "
               "timestamp INTEGER NOT NULL, data BLOB NOT NULL);",
               nullptr, nullptr, nullptr);
  for (const auto& [id, name, type] : topics) {
    const std::string sql = "INSERT INTO topics VALUES(" + std::to_string(id) + ", '" + name +
                            "', '" + type + "', 'cdr', '')";
    sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr);
  }
  sqlite3_stmt* insert = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO messages(topic_id, timestamp, data) VALUES(?, ?, ?)", -1,
                     &insert, nullptr);
  for (const SqliteRow& row : rows) {
    sqlite3_bind_int(insert, 1, row.topic_id);
    sqlite3_bind_int64(insert, 2, row.timestamp_ns);
    sqlite3_bind_blob(insert, 3, row.data.data(), static_cast<int>(row.data.size()),
                      SQLITE_TRANSIENT);
    sqlite3_step(insert);
    sqlite3_reset(insert);
  }
  sqlite3_finalize(insert);
  sqlite3_close(db);
}

}  // namespace millimap::testing
