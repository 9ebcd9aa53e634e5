#pragma once
// Frames as float32 record files (KITTI velodyne style: little-endian float32 values, one record
// of `fields.size()` values per point, no header) and back. Decoding maps header fields to
// struct members by name, so a file with fewer or reordered fields (real data) still reads;
// missing members keep their defaults. Every decoding error is an InputError naming `file`.

#include <string>
#include <vector>

#include "sim/recording/recording.h"

namespace millimap {

// The largest integer float32 holds exactly (2^24): element ids and rings must stay below it.
constexpr uint32_t kMaxExactFloatInteger = 1u << 24;

std::string EncodeRadarPoints(const std::vector<RadarPoint>& points);  // RadarFields() order
std::string EncodeLidarPoints(const std::vector<LidarPoint>& points);  // LidarFields() order
// The same with only `fields`: a subset of the default layout, in its order, starting x, y, z
// (imported data writes only the fields it knows; std::invalid_argument otherwise).
std::string EncodeRadarPoints(const std::vector<RadarPoint>& points,
                              const std::vector<FieldSpec>& fields);
std::string EncodeLidarPoints(const std::vector<LidarPoint>& points,
                              const std::vector<FieldSpec>& fields);
// The columns of `defaults` that `fields` picks, checked as above.
std::vector<int> DefaultColumns(const std::vector<FieldSpec>& fields,
                                const std::vector<FieldSpec>& defaults);
std::string EncodeFloats(const std::vector<float>& values);

// `bytes` must hold a whole number of records of `fields`, with `expected_records` records.
std::vector<RadarPoint> DecodeRadarPoints(const std::string& bytes,
                                          const std::vector<FieldSpec>& fields,
                                          size_t expected_records, const std::string& file);
std::vector<LidarPoint> DecodeLidarPoints(const std::string& bytes,
                                          const std::vector<FieldSpec>& fields,
                                          size_t expected_records, const std::string& file);
std::vector<float> DecodeFloats(const std::string& bytes, size_t expected_values,
                                const std::string& file);

// Checks that a file of `size` bytes holds `expected_records` records of `num_fields` float32
// values; an InputError naming `file` (truncated, not a multiple, count mismatch) otherwise.
void CheckRecordFileSize(uint64_t size, size_t num_fields, size_t expected_records,
                         const std::string& file);

// Reads a whole file; an InputError naming it when it is missing or unreadable.
std::string ReadWholeFile(const std::string& path);

}  // namespace millimap
