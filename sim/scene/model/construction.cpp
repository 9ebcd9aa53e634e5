#include "sim/scene/model/construction.h"

#include <optional>
#include <sstream>

#include "sim/core/error.h"

namespace millimap {

const FieldTable<LidarSurface>& LidarSurfaceFields() {
  using L = LidarSurface;
  static const FieldTable<LidarSurface> table = {
      Required(Field("reflectance", &L::reflectance, Within("[]", 0, 1),
                     "diffuse (Lambertian) reflectance at 905 nm")),
      Field("transmittance", &L::transmittance, Within("[]", 0, 1),
            "fraction of the beam that passes through (default 0)"),
  };
  return table;
}

bool LidarSurface::IsValid(std::string* error) const {
  if (!CheckFields(LidarSurfaceFields(), *this, error)) return false;
  if (reflectance + transmittance > 1.0) {
    std::ostringstream s;
    s << "reflectance + transmittance = " << reflectance + transmittance
      << " exceeds 1 (energy conservation)";
    if (error != nullptr) *error = s.str();
    return false;
  }
  return true;
}

const FieldTable<Construction>& ConstructionFields() {
  using C = Construction;
  static const FieldTable<Construction> table = [] {
    std::string known;
    for (int i = 0; i < kNumSemanticClasses; ++i) {
      known += (known.empty() ? "" : ", ") + std::string(ToString(static_cast<SemanticClass>(i)));
    }
    const FieldWord<C> word = {[](const C& c) { return std::string(ToString(c.semantic_class)); },
                               [](const std::string& name, C* c) {
                                 const std::optional<SemanticClass> s = ParseSemanticClass(name);
                                 if (s) c->semantic_class = *s;
                                 return s.has_value();
                               },
                               "semantic class", known};
    return FieldTable<C>{
        Required(WordField<C>("class", word, "semantic class of the surfaces built of it")),
        Required(Section("lidar", &C::lidar, LidarSurfaceFields(), "905 nm surface")),
    };
  }();
  return table;
}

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

void ConstructionLibrary::SetSpread(const std::string& name, ConstructionSpread spread) {
  spreads_[name] = std::move(spread);
}

const ConstructionSpread* ConstructionLibrary::FindSpread(const std::string& name) const {
  const auto it = spreads_.find(name);
  return it == spreads_.end() ? nullptr : &it->second;
}

std::vector<std::string> ConstructionLibrary::Names() const {
  std::vector<std::string> names;
  for (const auto& [n, c] : by_name_) names.push_back(n);
  return names;
}

}  // namespace millimap
