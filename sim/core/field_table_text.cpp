#include "sim/core/field_table_text.h"

#include "sim/core/number_text.h"

namespace millimap {
namespace {

template <typename T>
void WriteList(std::ostream& out, const std::vector<T>& list) {
  out << "[";
  for (size_t i = 0; i < list.size(); ++i) {
    if (i > 0) out << ", ";
    WriteValue(out, list[i]);
  }
  out << "]";
}

}  // namespace

void WriteValue(std::ostream& out, bool value) { out << (value ? "true" : "false"); }
void WriteValue(std::ostream& out, int value) { out << value; }
void WriteValue(std::ostream& out, int64_t value) { out << value; }
void WriteValue(std::ostream& out, uint64_t value) { out << value; }
void WriteValue(std::ostream& out, double value) { out << FormatNumber(value); }
void WriteValue(std::ostream& out, const std::optional<double>& value) {
  if (value) {
    WriteValue(out, *value);
  } else {
    out << "null";
  }
}
void WriteValue(std::ostream& out, const std::string& value) {
  out << '"';
  for (const char c : value) {
    if (c == '"' || c == '\\') out << '\\';
    out << c;
  }
  out << '"';
}
void WriteValue(std::ostream& out, const Eigen::Vector3d& value) {
  WriteList(out, std::vector<double>{value.x(), value.y(), value.z()});
}
void WriteValue(std::ostream& out, const std::vector<int>& value) { WriteList(out, value); }
void WriteValue(std::ostream& out, const std::vector<double>& value) { WriteList(out, value); }
void WriteValue(std::ostream& out, const std::vector<Eigen::Vector3d>& value) {
  WriteList(out, value);
}

}  // namespace millimap
