#include "tools/config/field_table_yaml.h"

#include "sim/core/error.h"

namespace millimap::config {

void ReadValue(const ConfigNode& node, bool* value) { *value = node.As<bool>(); }
void ReadValue(const ConfigNode& node, int* value) { *value = node.As<int>(); }
void ReadValue(const ConfigNode& node, int64_t* value) { *value = node.As<int64_t>(); }
void ReadValue(const ConfigNode& node, uint64_t* value) { *value = node.As<uint64_t>(); }
void ReadValue(const ConfigNode& node, double* value) { *value = node.As<double>(); }
void ReadValue(const ConfigNode& node, std::optional<double>* value) {
  if (node.IsNull()) {
    value->reset();  // "null", as WriteValue writes an absent one
  } else {
    *value = node.As<double>();
  }
}
void ReadValue(const ConfigNode& node, std::string* value) { *value = node.As<std::string>(); }
void ReadValue(const ConfigNode& node, Eigen::Vector3d* value) {
  const std::vector<double> v = node.As<std::vector<double>>();
  if (v.size() != 3) node.Fail("expected [x, y, z]");
  *value = {v[0], v[1], v[2]};
}
void ReadValue(const ConfigNode& node, std::vector<int>* value) {
  *value = node.As<std::vector<int>>();
}
void ReadValue(const ConfigNode& node, std::vector<double>* value) {
  *value = node.As<std::vector<double>>();
}
void ReadValue(const ConfigNode& node, std::vector<Eigen::Vector3d>* value) {
  node.RequireSequence();
  value->clear();
  for (size_t i = 0; i < node.size(); ++i) {
    const std::vector<double> v = node.At(i).As<std::vector<double>>();
    if (v.size() != 3) node.At(i).Fail("expected [x, y, z]");
    value->emplace_back(v[0], v[1], v[2]);
  }
}

// Recursive, not a loop: assigning a ConfigNode would assign its YAML node's content.
ConfigNode NodeOfKey(const ConfigNode& node, const std::string& key_path) {
  if (key_path.empty() || node.IsNull()) return node;
  if (key_path[0] == '.') return NodeOfKey(node, key_path.substr(1));
  if (key_path[0] == '[') {
    const size_t close = key_path.find(']');
    if (close == std::string::npos || !node.IsSequence()) return node;
    const size_t index = std::stoul(key_path.substr(1, close - 1));
    if (index >= node.size()) return node;
    return NodeOfKey(node.At(index), key_path.substr(close + 1));
  }
  const std::string name = key_path.substr(0, key_path.find_first_of(".["));
  if (!node.Has(name)) return node;
  return NodeOfKey(node[name], key_path.substr(name.size()));
}

void FailAtKey(const ConfigNode& node, const std::string& error) {
  std::string key, what = error;
  if (error.rfind("key '", 0) == 0 && error.find("': ") != std::string::npos) {
    const size_t close = error.find("': ");
    key = error.substr(5, close - 5);
    what = error.substr(close + 3);
  } else if (const size_t colon = error.find(": "); colon != std::string::npos) {
    key = error.substr(0, colon);
    what = error.substr(colon + 2);
  }
  const std::string path =
      node.key_path().empty() ? key : (key.empty() ? node.key_path() : node.key_path() + "." + key);
  const ConfigNode at = NodeOfKey(node, key);
  std::string where = node.file();
  if (at.line() > 0) where += ":" + std::to_string(at.line());
  if (!path.empty()) where += ": key '" + path + "'";
  ThrowInputError(where, what);
}

}  // namespace millimap::config
