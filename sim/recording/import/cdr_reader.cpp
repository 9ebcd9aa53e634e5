#include "sim/recording/import/cdr_reader.h"

#include <cstdio>
#include <cstring>

#include "sim/core/error.h"

namespace millimap {

CdrReader::CdrReader(const std::string& data, std::string where)
    : data_(data), where_(std::move(where)) {
  RequireInput(data_.size() >= 4, where_,
               "CDR buffer of " + std::to_string(data_.size()) +
                   " bytes, shorter than its 4-byte encapsulation header");
  const unsigned id = (static_cast<unsigned char>(data_[0]) << 8) |
                      static_cast<unsigned char>(data_[1]);
  char hex[8];
  std::snprintf(hex, sizeof(hex), "%04x", id);
  RequireInput(id <= 1, where_,
               std::string("CDR representation id 0x") + hex +
                   ", expected 0x0000 (CDR_BE) or 0x0001 (CDR_LE)");
  big_endian_ = id == 0;
}

void CdrReader::Align(size_t size) {
  const size_t body = pos_ - 4;  // alignment counts from the end of the encapsulation header
  pos_ += (size - body % size) % size;
}

const unsigned char* CdrReader::Take(size_t size, const char* what) {
  if (pos_ > data_.size() || data_.size() - pos_ < size) {
    ThrowInputError(where_, std::string("CDR buffer of ") + std::to_string(data_.size()) +
                                " bytes ends at byte " + std::to_string(pos_) + ", reading " +
                                what + " needs " + std::to_string(size));
  }
  const auto* p = reinterpret_cast<const unsigned char*>(data_.data()) + pos_;
  pos_ += size;
  return p;
}

namespace {
uint64_t Unsigned(const unsigned char* p, size_t size, bool big_endian) {
  uint64_t v = 0;
  for (size_t i = 0; i < size; ++i) {
    v |= static_cast<uint64_t>(p[i]) << (8 * (big_endian ? size - 1 - i : i));
  }
  return v;
}
}  // namespace

uint8_t CdrReader::U8() { return *Take(1, "a uint8"); }

uint16_t CdrReader::U16() {
  Align(2);
  return static_cast<uint16_t>(Unsigned(Take(2, "a uint16"), 2, big_endian_));
}

uint32_t CdrReader::U32() {
  Align(4);
  return static_cast<uint32_t>(Unsigned(Take(4, "a uint32"), 4, big_endian_));
}

uint64_t CdrReader::U64() {
  Align(8);
  return Unsigned(Take(8, "a uint64"), 8, big_endian_);
}

float CdrReader::F32() {
  Align(4);
  const uint32_t bits = static_cast<uint32_t>(Unsigned(Take(4, "a float32"), 4, big_endian_));
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

double CdrReader::F64() {
  Align(8);
  const uint64_t bits = Unsigned(Take(8, "a float64"), 8, big_endian_);
  double d;
  std::memcpy(&d, &bits, 8);
  return d;
}

std::string CdrReader::String() {
  const uint32_t length = U32();
  const unsigned char* p = Take(length, "a string");
  // The length counts the terminating NUL; an empty string may be written with length 0.
  const size_t chars = length > 0 && p[length - 1] == 0 ? length - 1 : length;
  return std::string(reinterpret_cast<const char*>(p), chars);
}

uint32_t CdrReader::SequenceLength(size_t element_size) {
  const uint32_t n = U32();
  const size_t left = data_.size() - pos_;
  if (static_cast<uint64_t>(n) * element_size > left) {
    ThrowInputError(where_, "CDR sequence of " + std::to_string(n) + " elements of " +
                                std::to_string(element_size) + " bytes at byte " +
                                std::to_string(pos_) + ", only " + std::to_string(left) +
                                " bytes left");
  }
  return n;
}

std::vector<float> CdrReader::F32Sequence() {
  const uint32_t n = SequenceLength(4);
  std::vector<float> values(n);
  for (uint32_t i = 0; i < n; ++i) values[i] = F32();
  return values;
}

std::string CdrReader::U8Sequence() {
  const uint32_t n = SequenceLength(1);
  const unsigned char* p = Take(n, "uint8[]");
  return std::string(reinterpret_cast<const char*>(p), n);
}

}  // namespace millimap
