#pragma once
// A reader of ROS 2 messages in CDR (OMG DDS-XTypes 1.3, section 7.4: XCDR version 1, the
// "plain CDR" ROS 2 serialises with): a 4-byte encapsulation header (representation id 0x0000
// CDR big-endian or 0x0001 CDR little-endian, then 2 option bytes), then the fields in order,
// each primitive aligned to its own size (1, 2, 4 or 8 bytes) counted from the end of the
// encapsulation header. Strings are a uint32 length (terminating NUL included) and the bytes;
// sequences a uint32 element count and the elements; fixed arrays just the elements.
// Every read past the end is an InputError naming `where` (file, offset) and what was read.

#include <cstdint>
#include <string>
#include <vector>

namespace millimap {

class CdrReader {
 public:
  // `data` must outlive the reader. InputError when it is shorter than the 4-byte header or the
  // representation is not XCDR1 (PL_CDR and XCDR2 are not what ROS 2 writes by default).
  CdrReader(const std::string& data, std::string where);

  uint8_t U8();
  bool Bool() { return U8() != 0; }
  uint16_t U16();
  int32_t I32() { return static_cast<int32_t>(U32()); }
  uint32_t U32();
  uint64_t U64();
  float F32();
  double F64();
  std::string String();
  // A sequence length, checked against the bytes left at `element_size` bytes an element.
  uint32_t SequenceLength(size_t element_size);
  std::vector<float> F32Sequence();
  std::string U8Sequence();  // uint8[] as bytes

  size_t offset() const { return pos_; }  // from the start of the buffer, header included

 private:
  void Align(size_t size);
  const unsigned char* Take(size_t size, const char* what);

  const std::string& data_;
  std::string where_;
  bool big_endian_ = false;
  size_t pos_ = 4;
};

}  // namespace millimap
