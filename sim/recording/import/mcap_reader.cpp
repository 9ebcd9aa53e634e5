#include "sim/recording/import/mcap_reader.h"

#include <cstring>

#include "sim/core/error.h"
#include "sim/recording/import/decompression.h"

namespace millimap {
namespace {

constexpr unsigned char kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
enum Opcode : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kDataEnd = 0x0F,
};
constexpr uint64_t kRecordHeaderSize = 9;  // opcode + uint64 length

// Little-endian fields of a record's content, bounds checked.
class Cursor {
 public:
  Cursor(const std::string& bytes, std::string where) : b_(bytes), where_(std::move(where)) {}
  uint64_t Unsigned(size_t size, const char* what) {
    Need(size, what);
    uint64_t v = 0;
    for (size_t i = 0; i < size; ++i) {
      v |= uint64_t(static_cast<unsigned char>(b_[pos_ + i])) << (8 * i);
    }
    pos_ += size;
    return v;
  }
  uint16_t U16(const char* what) { return static_cast<uint16_t>(Unsigned(2, what)); }
  uint32_t U32(const char* what) { return static_cast<uint32_t>(Unsigned(4, what)); }
  uint64_t U64(const char* what) { return Unsigned(8, what); }
  std::string Bytes(uint64_t n, const char* what) {
    Need(n, what);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  std::string String(const char* what) { return Bytes(U32(what), what); }
  size_t pos() const { return pos_; }
  size_t left() const { return b_.size() - pos_; }

 private:
  void Need(uint64_t n, const char* what) {
    if (n > b_.size() - pos_) {
      ThrowInputError(where_, std::string("record ends at byte ") + std::to_string(pos_) +
                                  " of " + std::to_string(b_.size()) + ", reading " + what +
                                  " needs " + std::to_string(n));
    }
  }
  const std::string& b_;
  std::string where_;
  size_t pos_ = 0;
};

uint64_t LittleEndian64(const char* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= uint64_t(static_cast<unsigned char>(p[i])) << (8 * i);
  return v;
}

const char* OpcodeName(uint8_t opcode) {
  switch (opcode) {
    case kHeader: return "Header";
    case kFooter: return "Footer";
    case kSchema: return "Schema";
    case kChannel: return "Channel";
    case kMessage: return "Message";
    case kChunk: return "Chunk";
    case kDataEnd: return "DataEnd";
    default: return "record";
  }
}

}  // namespace

McapReader::McapReader(const std::string& path) : path_(path), in_(path, std::ios::binary) {
  RequireInput(in_.good(), path, "cannot open file (missing?)");
  in_.seekg(0, std::ios::end);
  size_ = static_cast<uint64_t>(in_.tellg());
  in_.seekg(0);
  char magic[8] = {};
  in_.read(magic, 8);
  RequireInput(in_.gcount() == 8 && std::memcmp(magic, kMagic, 8) == 0, path + ": offset 0",
               "expected the MCAP magic 89 4D 43 41 50 30 0D 0A");
}

bool McapReader::HandleRecord(uint8_t opcode, const std::string& content,
                              const std::string& where, bool salvage,
                              const std::function<bool(const McapMessage&)>& on_message) {
  Cursor c(content, where);
  if (opcode == kSchema) {
    McapSchema s;
    s.id = c.U16("the schema id");
    s.name = c.String("the schema name");
    s.encoding = c.String("the schema encoding");
    schemas_[s.id] = s;
  } else if (opcode == kChannel) {
    McapChannel ch;
    ch.id = c.U16("the channel id");
    ch.schema_id = c.U16("the schema id");
    ch.topic = c.String("the topic");
    ch.message_encoding = c.String("the message encoding");
    channels_[ch.id] = ch;
  } else if (opcode == kMessage) {
    McapMessage m;
    m.channel_id = c.U16("the channel id");
    c.U32("the sequence");
    m.log_time = c.U64("the log time");
    c.U64("the publish time");
    m.where = where;
    m.data = c.Bytes(c.left(), "the message data");
    if (!channels_.count(m.channel_id)) {
      const std::string what = "message on channel " + std::to_string(m.channel_id) +
                               ", which no Channel record declared";
      if (!salvage) ThrowInputError(where, what);
      if (stats_.first_drop.empty()) stats_.first_drop = where + ": " + what;
      ++stats_.dropped_records;
      return true;
    }
    return on_message(m);
  }
  return true;
}

bool McapReader::ParseRecords(const std::string& bytes, uint64_t chunk_offset, bool partial,
                              const std::function<bool(const McapMessage&)>& on_message) {
  size_t pos = 0;
  while (pos < bytes.size()) {
    const std::string where = path_ + ": offset " + std::to_string(chunk_offset) +
                              " (chunk), record at byte " + std::to_string(pos) + " of its records";
    const size_t left = bytes.size() - pos;
    const uint64_t length =
        left < kRecordHeaderSize ? 0 : LittleEndian64(bytes.data() + pos + 1);
    if (left < kRecordHeaderSize || left - kRecordHeaderSize < length) {
      const std::string what = "record runs past the end of its chunk's records";
      if (!partial) ThrowInputError(where, what);
      ++stats_.dropped_records;  // the record the truncation cut
      if (stats_.first_drop.empty()) stats_.first_drop = where + ": " + what + " (truncated)";
      return true;
    }
    const uint8_t opcode = static_cast<unsigned char>(bytes[pos]);
    const std::string content = bytes.substr(pos + kRecordHeaderSize, length);
    if (!HandleRecord(opcode, content, where, partial, on_message)) return false;
    pos += kRecordHeaderSize + length;
  }
  return true;
}

bool McapReader::ReadChunk(const std::string& content, uint64_t offset, bool salvage,
                           bool truncated,
                           const std::function<bool(const McapMessage&)>& on_message) {
  const std::string where = path_ + ": offset " + std::to_string(offset);
  try {
    Cursor c(content, where + " (Chunk)");
    c.U64("message_start_time");
    c.U64("message_end_time");
    const uint64_t size = c.U64("uncompressed_size");
    const uint32_t crc = c.U32("uncompressed_crc");
    const std::string compression = c.String("compression");
    const uint64_t declared = c.U64("records length");
    const uint64_t available = std::min<uint64_t>(declared, c.left());
    RequireInput(truncated || available == declared, where,
                 "chunk declares " + std::to_string(declared) + " bytes of records, holds " +
                     std::to_string(available));
    const Decompressed records = Decompress(compression, content.data() + c.pos(), available,
                                            size, where + " (Chunk)", truncated);
    RequireInput(!records.complete || crc == 0 ||
                     Crc32(records.bytes.data(), records.bytes.size()) == crc,
                 where, "chunk CRC-32 does not match its records (corrupt)");
    return ParseRecords(records.bytes, offset, truncated || !records.complete, on_message);
  } catch (const InputError& e) {
    if (!salvage) throw;
    if (stats_.first_drop.empty()) stats_.first_drop = e.what();
    ++stats_.dropped_records;
    return true;
  }
}

McapScanStats McapReader::Scan(bool salvage,
                               const std::function<bool(const McapMessage&)>& on_message) {
  stats_ = McapScanStats{};
  in_.clear();
  in_.seekg(8);
  uint64_t pos = 8;
  auto truncated = [&](const std::string& what) {
    const std::string message = path_ + ": offset " + std::to_string(pos) + ": " + what +
                                " (file of " + std::to_string(size_) + " bytes: truncated?)";
    if (!salvage) throw InputError(message);
    if (stats_.first_drop.empty()) stats_.first_drop = message;
  };
  while (true) {
    if (size_ - pos < kRecordHeaderSize) {
      truncated(pos == size_ ? "file ends without its Footer record"
                             : "file ends inside a record header");
      break;
    }
    char head[kRecordHeaderSize];
    in_.read(head, kRecordHeaderSize);
    const uint8_t opcode = static_cast<unsigned char>(head[0]);
    const uint64_t length = LittleEndian64(head + 1);
    if (opcode == kFooter || opcode == kDataEnd) break;  // the summary repeats what we read
    const uint64_t left = size_ - pos - kRecordHeaderSize;
    const bool cut = length > left;
    std::string content(cut ? left : length, '\0');
    in_.read(content.data(), static_cast<std::streamsize>(content.size()));
    RequireInput(in_.gcount() == static_cast<std::streamsize>(content.size()), path_,
                 "cannot read " + std::to_string(content.size()) + " bytes at offset " +
                     std::to_string(pos));
    if (cut) {
      truncated(std::string(OpcodeName(opcode)) + " record of " + std::to_string(length) +
                " bytes runs past the end of the file");
      ++stats_.dropped_records;
      if (opcode == kChunk) ReadChunk(content, pos, true, true, on_message);
      break;
    }
    const std::string where = path_ + ": offset " + std::to_string(pos);
    const bool go_on = opcode == kChunk
                           ? ReadChunk(content, pos, salvage, false, on_message)
                           : HandleRecord(opcode, content, where, salvage, on_message);
    if (!go_on) break;
    pos += kRecordHeaderSize + length;
  }
  return stats_;
}

}  // namespace millimap
