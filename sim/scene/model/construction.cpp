#include "sim/scene/model/construction.h"

#include <sstream>

#include "sim/core/error.h"

namespace millimap {

double Construction::TotalThickness() const {
  double total = 0;
  for (const MaterialLayer& layer : layers) total += layer.thickness_m;
  return total;
}

std::string Construction::ToString() const {
  std::ostringstream s;
  s << name << " (" << millimap::ToString(semantic_class) << "):";
  for (const MaterialLayer& layer : layers)
    s << " " << layer.material << " " << layer.thickness_m * 1000 << " mm";
  return s.str();
}

void ConstructionLibrary::Add(Construction construction) {
  const std::string name = construction.name;
  by_name_[name] = std::move(construction);
}

const Construction* ConstructionLibrary::Find(const std::string& name) const {
  const auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : &it->second;
}

const Construction& ConstructionLibrary::Require(const std::string& name,
                                                 const std::string& where) const {
  if (const Construction* c = Find(name)) return *c;
  std::string known;
  for (const auto& [n, c] : by_name_) known += (known.empty() ? "" : ", ") + n;
  ThrowInputError(where, "unknown construction '" + name + "' (known: " + known + ")");
}

std::vector<std::string> ConstructionLibrary::Names() const {
  std::vector<std::string> names;
  for (const auto& [n, c] : by_name_) names.push_back(n);
  return names;
}

}  // namespace millimap
