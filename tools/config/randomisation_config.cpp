#include "tools/config/randomisation_config.h"

#include <string>
#include <vector>

#include "tools/config/field_table_yaml.h"

namespace millimap::config {

RigRandomisationOptions ParseRigRandomisation(const ConfigNode& root) {
  root.RequireMap();
  RigRandomisationOptions o;
  std::vector<std::string> known;
  for (const DrawRangeField& f : RigRandomisationFields()) known.push_back(f.key);
  root.RejectUnknownKeys(known);
  for (const DrawRangeField& f : RigRandomisationFields()) {
    if (!root.Has(f.key)) continue;
    const std::vector<double> v = root[f.key].As<std::vector<double>>();
    if (v.size() != 2) root[f.key].Fail("expected a range [lo, hi]");
    o.*f.member = DrawRange{v[0], v[1]};
  }
  std::string error;
  if (!o.IsValid(&error)) FailAtKey(root, error);
  return o;
}

RigRandomisationOptions LoadRigRandomisation(const std::string& path) {
  return ParseRigRandomisation(ConfigNode::LoadFile(path));
}

}  // namespace millimap::config
