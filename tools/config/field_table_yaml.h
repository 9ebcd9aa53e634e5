#pragma once
// The YAML side of a field table (sim/core/field_table.h): reading a map into a struct with
// its unknown-key check, and the file:line of a key that a validation error names. Writing is
// sim/core/field_table_text.h's (WriteFields), which this includes.

#include <optional>
#include <ostream>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "sim/core/config_node.h"
#include "sim/core/field_table.h"
#include "sim/core/field_table_text.h"

namespace millimap::config {

// One value of the supported member types, read from `node` (an error naming its file, line
// and key when it does not convert).
void ReadValue(const ConfigNode& node, bool* value);
void ReadValue(const ConfigNode& node, int* value);
void ReadValue(const ConfigNode& node, int64_t* value);
void ReadValue(const ConfigNode& node, uint64_t* value);
void ReadValue(const ConfigNode& node, double* value);
void ReadValue(const ConfigNode& node, std::optional<double>* value);
void ReadValue(const ConfigNode& node, std::string* value);
void ReadValue(const ConfigNode& node, Eigen::Vector3d* value);  // [x, y, z]
void ReadValue(const ConfigNode& node, std::vector<int>* value);
void ReadValue(const ConfigNode& node, std::vector<double>* value);
void ReadValue(const ConfigNode& node, std::vector<Eigen::Vector3d>* value);  // [[x, y, z], ...]

// The keys of a table, in order (for the unknown-key check).
template <typename S>
std::vector<std::string> KeysOf(const FieldTable<S>& table) {
  std::vector<std::string> keys;
  for (const FieldEntry<S>& e : table) keys.push_back(e.key);
  return keys;
}

// Reads every key of `table` that the map `node` has into `*s`, in table order; absent keys
// keep their value, but for those Required and in use ("is missing"). A key that is neither in
// `table` nor in `also_known` (keys other parsers read) is an error. A null node reads nothing.
template <typename S>
void ReadFields(const ConfigNode& node, const FieldTable<S>& table, S* s,
                const std::vector<std::string>& also_known = {}) {
  if (node.IsNull()) return;
  node.RequireMap();
  std::vector<std::string> known = KeysOf(table);
  known.insert(known.end(), also_known.begin(), also_known.end());
  node.RejectUnknownKeys(known);
  for (const FieldEntry<S>& e : table) {
    if (e.required && (!e.in_use || e.in_use(*s))) node.RequireKey(e.key);
    if (e.section) {
      ReadFields(node[e.key], *e.section, s);
      continue;
    }
    if (!node.Has(e.key)) continue;
    const ConfigNode child = node[e.key];
    std::visit(
        [&](const auto& ref) {
          using Ref = std::decay_t<decltype(ref)>;
          if constexpr (std::is_same_v<Ref, FieldWord<S>>) {
            const std::string word = child.As<std::string>();
            if (!ref.read(word, s)) {
              child.Fail("unknown " + ref.what + " '" + word + "'; expected " + ref.choices);
            }
          } else {
            ReadValue(child, &ref(*s));
          }
        },
        e.ref);
  }
}

// The node a key path relative to `node` names ("antenna.tx_positions_half_wavelengths[1]",
// "boxes[0].size"), or its nearest ancestor that the file has.
ConfigNode NodeOfKey(const ConfigNode& node, const std::string& key_path);

// Throws the InputError "<file>:<line>: key '<path>': <what>" for a validation error of the
// struct read from `node`, "<key path>: <what>" or "key '<key path>': <what>", the line that of
// the key in the file (or of its nearest ancestor there), the path from the document's root.
[[noreturn]] void FailAtKey(const ConfigNode& node, const std::string& error);

}  // namespace millimap::config
