#include "sim/recording/record_codec.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "sim/core/error.h"

namespace millimap {
namespace {

static_assert(sizeof(float) == 4, "float32 records need 4-byte floats");

bool HostIsLittleEndian() {
  const uint32_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

void AppendFloat(std::string& out, float value) {
  char bytes[4];
  std::memcpy(bytes, &value, 4);
  if (!HostIsLittleEndian()) std::swap(bytes[0], bytes[3]), std::swap(bytes[1], bytes[2]);
  out.append(bytes, 4);
}

float FloatAt(const std::string& bytes, size_t index) {
  char raw[4];
  std::memcpy(raw, bytes.data() + 4 * index, 4);
  if (!HostIsLittleEndian()) std::swap(raw[0], raw[3]), std::swap(raw[1], raw[2]);
  float value = 0;
  std::memcpy(&value, raw, 4);
  return value;
}

// Column of field `name` in `fields`, or -1.
int ColumnOf(const std::vector<FieldSpec>& fields, const std::string& name) {
  for (size_t i = 0; i < fields.size(); ++i) {
    if (fields[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

// A float32 that must hold an integer in [lo, hi]; an error naming the file and record otherwise.
// (Casting NaN or an out-of-range float to an integer is undefined, so check first.)
long IntegerValue(float value, long lo, long hi, const std::string& file, size_t record,
                  const char* field) {
  if (!std::isfinite(value) || value != std::floor(value) || value < lo || value > hi) {
    std::ostringstream what;
    what << "record " << record << ": field '" << field << "' must be an integer in [" << lo << ", "
         << hi << "], got " << value;
    ThrowInputError(file, what.str());
  }
  return static_cast<long>(value);
}

// Columns of `wanted` names in the header layout; x, y and z are required.
std::vector<int> Columns(const std::vector<FieldSpec>& fields, const std::vector<FieldSpec>& wanted,
                         const std::string& file) {
  std::vector<int> columns;
  for (const FieldSpec& w : wanted) columns.push_back(ColumnOf(fields, w.name));
  for (int i = 0; i < 3; ++i) {
    RequireInput(columns[i] >= 0, file, "the header's field list has no '" + wanted[i].name + "'");
  }
  return columns;
}

}  // namespace

std::vector<int> DefaultColumns(const std::vector<FieldSpec>& fields,
                                const std::vector<FieldSpec>& defaults) {
  std::vector<int> columns;
  int previous = -1;
  for (const FieldSpec& field : fields) {
    const int column = ColumnOf(defaults, field.name);
    if (column < 0 || column <= previous || !(defaults[column] == field)) {
      throw std::invalid_argument("field '" + field.name +
                                  "' is not the next field of the default layout");
    }
    columns.push_back(column);
    previous = column;
  }
  if (columns.size() < 3 || columns[0] != 0 || columns[1] != 1 || columns[2] != 2) {
    throw std::invalid_argument("a record layout starts with x, y and z");
  }
  return columns;
}

void CheckRecordFileSize(uint64_t size, size_t num_fields, size_t expected_records,
                         const std::string& file) {
  RequireInput(num_fields > 0, file, "the stream has no fields");
  const uint64_t record_bytes = 4 * static_cast<uint64_t>(num_fields);
  if (size % record_bytes != 0) {
    ThrowInputError(file, "size " + std::to_string(size) + " bytes is not a multiple of the " +
                              std::to_string(record_bytes) + "-byte record (" +
                              std::to_string(num_fields) + " float32 fields): truncated?");
  }
  if (size / record_bytes != expected_records) {
    ThrowInputError(file, "holds " + std::to_string(size / record_bytes) +
                              " records, index.txt says " + std::to_string(expected_records));
  }
}

std::string ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) ThrowInputError(path, "cannot open file (missing?)");
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) ThrowInputError(path, "cannot read file");
  return content.str();
}

std::string EncodeRadarPoints(const std::vector<RadarPoint>& points) {
  return EncodeRadarPoints(points, RadarFields());
}

std::string EncodeRadarPoints(const std::vector<RadarPoint>& points,
                              const std::vector<FieldSpec>& fields) {
  const std::vector<int> columns = DefaultColumns(fields, RadarFields());
  std::string out;
  out.reserve(points.size() * fields.size() * 4);
  for (const RadarPoint& p : points) {
    if (p.element >= kMaxExactFloatInteger || p.bounces < 0 ||
        p.bounces >= static_cast<int>(kMaxExactFloatInteger)) {
      throw std::invalid_argument("radar point does not fit float32 records: " + p.ToString());
    }
    const float values[] = {p.x, p.y, p.z, p.velocity, p.snr_db, p.is_ghost ? 1.0f : 0.0f,
                            static_cast<float>(p.bounces), static_cast<float>(p.element),
                            static_cast<float>(p.semantic_class),
                            p.is_geometric_ghost ? 1.0f : 0.0f};
    for (int column : columns) AppendFloat(out, values[column]);
  }
  return out;
}

std::string EncodeLidarPoints(const std::vector<LidarPoint>& points) {
  return EncodeLidarPoints(points, LidarFields());
}

std::string EncodeLidarPoints(const std::vector<LidarPoint>& points,
                              const std::vector<FieldSpec>& fields) {
  const std::vector<int> columns = DefaultColumns(fields, LidarFields());
  std::string out;
  out.reserve(points.size() * fields.size() * 4);
  for (const LidarPoint& p : points) {
    if (p.ring < -1 || p.ring >= static_cast<int>(kMaxExactFloatInteger)) {
      throw std::invalid_argument("lidar ring does not fit float32 records: " + p.ToString());
    }
    const float values[] = {p.x, p.y, p.z, p.intensity, static_cast<float>(p.ring)};
    for (int column : columns) AppendFloat(out, values[column]);
  }
  return out;
}

std::string EncodeFloats(const std::vector<float>& values) {
  std::string out;
  out.reserve(values.size() * 4);
  for (float v : values) AppendFloat(out, v);
  return out;
}

std::vector<RadarPoint> DecodeRadarPoints(const std::string& bytes,
                                          const std::vector<FieldSpec>& fields,
                                          size_t expected_records, const std::string& file) {
  CheckRecordFileSize(bytes.size(), fields.size(), expected_records, file);
  const std::vector<int> c = Columns(fields, RadarFields(), file);
  const size_t n = fields.size();
  std::vector<RadarPoint> points(expected_records);
  for (size_t r = 0; r < expected_records; ++r) {
    RadarPoint& p = points[r];
    auto get = [&](int column) { return FloatAt(bytes, r * n + column); };
    p.x = get(c[0]);
    p.y = get(c[1]);
    p.z = get(c[2]);
    if (c[3] >= 0) p.velocity = get(c[3]);
    if (c[4] >= 0) p.snr_db = get(c[4]);
    if (c[5] >= 0) p.is_ghost = IntegerValue(get(c[5]), 0, 1, file, r, "is_ghost") == 1;
    const long max_id = kMaxExactFloatInteger - 1;
    if (c[6] >= 0)
      p.bounces = static_cast<int>(IntegerValue(get(c[6]), 0, max_id, file, r, "bounces"));
    if (c[7] >= 0)
      p.element = static_cast<uint32_t>(IntegerValue(get(c[7]), 0, max_id, file, r, "element"));
    if (c[8] >= 0) {
      p.semantic_class = static_cast<SemanticClass>(
          IntegerValue(get(c[8]), 0, kNumSemanticClasses - 1, file, r, "class"));
    }
    if (c[9] >= 0) {
      p.is_geometric_ghost = IntegerValue(get(c[9]), 0, 1, file, r, "ghost_geometric") == 1;
    }
  }
  return points;
}

std::vector<LidarPoint> DecodeLidarPoints(const std::string& bytes,
                                          const std::vector<FieldSpec>& fields,
                                          size_t expected_records, const std::string& file) {
  CheckRecordFileSize(bytes.size(), fields.size(), expected_records, file);
  const std::vector<int> c = Columns(fields, LidarFields(), file);
  const size_t n = fields.size();
  std::vector<LidarPoint> points(expected_records);
  for (size_t r = 0; r < expected_records; ++r) {
    LidarPoint& p = points[r];
    auto get = [&](int column) { return FloatAt(bytes, r * n + column); };
    p.x = get(c[0]);
    p.y = get(c[1]);
    p.z = get(c[2]);
    if (c[3] >= 0) p.intensity = get(c[3]);
    if (c[4] >= 0) {
      p.ring =
          static_cast<int>(IntegerValue(get(c[4]), -1, kMaxExactFloatInteger - 1, file, r, "ring"));
    }
  }
  return points;
}

std::vector<float> DecodeFloats(const std::string& bytes, size_t expected_values,
                                const std::string& file) {
  CheckRecordFileSize(bytes.size(), 1, expected_values, file);
  std::vector<float> values(expected_values);
  for (size_t i = 0; i < expected_values; ++i) values[i] = FloatAt(bytes, i);
  return values;
}

}  // namespace millimap
