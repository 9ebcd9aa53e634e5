#pragma once
// A struct written through its field table (sim/core/field_table.h) as commented YAML text,
// one line per key ("key: value  # comment"); no YAML library is needed to write it, so torch-
// free option libraries (models/options) write their files with it. Numbers are the shortest
// decimal that reads back bit-exactly, so reading the text back gives the same struct.
// tools/config/field_table_yaml.h reads the text.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "sim/core/field_table.h"

namespace millimap {

// One value of the supported member types as YAML flow text.
void WriteValue(std::ostream& out, bool value);
void WriteValue(std::ostream& out, int value);
void WriteValue(std::ostream& out, int64_t value);
void WriteValue(std::ostream& out, uint64_t value);
void WriteValue(std::ostream& out, double value);                        // shortest round-trip
void WriteValue(std::ostream& out, const std::optional<double>& value);  // null when absent
void WriteValue(std::ostream& out, const std::string& value);            // double-quoted
void WriteValue(std::ostream& out, const Eigen::Vector3d& value);        // [x, y, z]
void WriteValue(std::ostream& out, const std::vector<int>& value);
void WriteValue(std::ostream& out, const std::vector<double>& value);
void WriteValue(std::ostream& out, const std::vector<Eigen::Vector3d>& value);

// The value of entry `e` (not a section) of `s`, as flow text.
template <typename S>
void WriteEntryValue(std::ostream& out, const FieldEntry<S>& e, const S& s) {
  std::visit(
      [&](const auto& ref) {
        using Ref = std::decay_t<decltype(ref)>;
        if constexpr (std::is_same_v<Ref, FieldWord<S>>) {
          out << ref.write(s);
        } else {
          WriteValue(out, FieldEntry<S>::Get(ref, s));
        }
      },
      e.ref);
}

// Writes `s` as YAML, one line per key ("key: value  # comment") and per section
// ("key:  # comment", its keys two spaces deeper), `indent` spaces deep. Entries not in use
// are left out.
template <typename S>
void WriteFields(std::ostream& out, const FieldTable<S>& table, const S& s, int indent = 0) {
  const std::string pad(static_cast<size_t>(indent), ' ');
  for (const FieldEntry<S>& e : table) {
    if (e.in_use && !e.in_use(s)) continue;
    out << pad << e.key << ":";
    if (!e.section) {
      out << " ";
      WriteEntryValue(out, e, s);
    }
    if (!e.comment.empty()) out << "  # " << e.comment;
    out << "\n";
    if (e.section) WriteFields(out, *e.section, s, indent + 2);
  }
}

// Writes `s` as one YAML flow map, "{key: value, key: {key: value}}", without comments: a record
// on one line (a log entry, a sidecar's progress). Entries not in use are left out.
template <typename S>
void WriteFlowFields(std::ostream& out, const FieldTable<S>& table, const S& s) {
  out << "{";
  bool first = true;
  for (const FieldEntry<S>& e : table) {
    if (e.in_use && !e.in_use(s)) continue;
    out << (first ? "" : ", ") << e.key << ": ";
    first = false;
    if (e.section) {
      WriteFlowFields(out, *e.section, s);
      continue;
    }
    WriteEntryValue(out, e, s);
  }
  out << "}";
}

}  // namespace millimap
