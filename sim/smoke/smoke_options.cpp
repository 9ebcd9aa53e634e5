#include "sim/smoke/smoke_options.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace millimap {

double ExtinctionFromVisibility(double visibility_m) { return kLn20 / visibility_m; }

double VisibilityFromExtinction(double extinction_per_m) {
  return extinction_per_m > 0 ? kLn20 / extinction_per_m : std::numeric_limits<double>::infinity();
}

double SmokeDensity::Extinction() const {
  if (visibility_m) return ExtinctionFromVisibility(*visibility_m);
  if (soot_density_g_m3) return mass_extinction_m2_per_g * *soot_density_g_m3;
  return 0.0;
}

static bool Fail(std::string* error, const std::string& text) {
  if (error != nullptr) *error = text;
  return false;
}

// Finite: Within("()", 0, kNoBound) leaves out infinity, which Above(0) admits.
const FieldTable<SmokeDensity>& SmokeDensityFields() {
  using D = SmokeDensity;
  static const FieldTable<SmokeDensity> table = {
      // Exactly one of the two (IsValid).
      Field("visibility_m", &D::visibility_m, Within("()", 0, kNoBound, "m"),
            "m, meteorological optical range V; alpha = ln(20) / V"),
      Field("soot_density_g_m3", &D::soot_density_g_m3, Within("[)", 0, kNoBound, "g/m^3"),
            "g/m^3, soot mass concentration rho; alpha = K_m rho"),
      Field("mass_extinction_m2_per_g", &D::mass_extinction_m2_per_g,
            Within("()", 0, kNoBound, "m^2/g"), "m^2/g, K_m for visible light (NIST FDS: 8.7)"),
  };
  return table;
}

bool SmokeDensity::IsValid(std::string* error, const std::string& key) const {
  if (visibility_m.has_value() == soot_density_g_m3.has_value()) {
    return Fail(error, key + ": give exactly one of visibility_m or soot_density_g_m3");
  }
  return CheckFields(SmokeDensityFields(), *this, error, key + ".");
}

std::string SmokeDensity::ToString() const {
  std::ostringstream s;
  if (visibility_m) s << "visibility " << *visibility_m << " m";
  if (soot_density_g_m3) {
    s << "soot " << *soot_density_g_m3 << " g/m^3 x " << mass_extinction_m2_per_g << " m^2/g";
  }
  s << " (alpha " << Extinction() << " /m)";
  return s.str();
}

const FieldTable<SmokeBoxOptions>& SmokeBoxFields() {
  using B = SmokeBoxOptions;
  static const FieldTable<SmokeBoxOptions> table = {
      Required(Field("center", &B::center, Finite(), "m, box centre x, y, z (scene frame)")),
      Required(
          Field("size", &B::size, Within("()", 0, kNoBound, "m"), "m, edge lengths along x, y, z")),
      Required(Section("density", &B::density, SmokeDensityFields(),
                       "exactly one of visibility_m or soot_density_g_m3")),
  };
  return table;
}

// The density's rules are checked with the box's (its section).
bool SmokeBoxOptions::IsValid(std::string* error, const std::string& key) const {
  return CheckFields(SmokeBoxFields(), *this, error, key + ".") &&
         density.IsValid(error, key + ".density");
}

const FieldTable<HotLayerOptions>& HotLayerFields() {
  using H = HotLayerOptions;
  static const FieldTable<HotLayerOptions> table = {
      Required(Section("density", &H::density, SmokeDensityFields(),
                       "density well above the interface")),
      Required(Field("initial_height_m", &H::initial_height_m, Finite(),
                     "m, interface height z_i at t = 0 (scene frame, floor at 0)")),
      Field("descent_rate_m_per_s", &H::descent_rate_m_per_s, Within("[)", 0, kNoBound, "m/s"),
            "m/s, how fast the interface comes down"),
      // Checked against initial_height_m in IsValid.
      Field("min_height_m", &H::min_height_m, AnyValue(), "m, the interface stops here"),
      Field("transition_m", &H::transition_m, Within("()", 0, kNoBound, "m"),
            "m, 10 %-90 % thickness of the smooth transition"),
  };
  return table;
}

bool HotLayerOptions::IsValid(std::string* error, const std::string& key) const {
  if (!CheckFields(HotLayerFields(), *this, error, key + ".")) return false;
  if (!(min_height_m <= initial_height_m)) {
    return Fail(error, key + ".min_height_m: expected <= initial_height_m");
  }
  return density.IsValid(error, key + ".density");
}

const FieldTable<SmokeOptions>& SmokeFields() {
  using O = SmokeOptions;
  using K = O::Kind;
  const auto kind_is = [](K kind) { return [kind](const O& o) { return o.kind == kind; }; };
  static const FieldTable<SmokeOptions> table = {
      Required(WordField<O>("kind",
                            {[](const O& o) { return std::string(ToString(o.kind)); },
                             [](const std::string& word, O* o) {
                               for (K k : {K::kClear, K::kUniform, K::kBoxes, K::kHotLayer}) {
                                 if (word == ToString(k)) o->kind = k;
                               }
                               return word == ToString(o->kind);
                             },
                             "smoke kind", "clear, uniform, boxes or hot_layer"},
                            "clear | uniform | boxes | hot_layer")),
      Required(Section("density", &O::uniform, SmokeDensityFields(),
                       "uniform: exactly one of visibility_m or soot_density_g_m3",
                       kind_is(K::kUniform))),
      Required(Section("hot_layer", &O::hot_layer, HotLayerFields(),
                       "hot_layer: a ceiling layer that descends", kind_is(K::kHotLayer))),
  };
  return table;
}

bool SmokeOptions::IsValid(std::string* error) const {
  switch (kind) {
    case Kind::kClear:
      return true;
    case Kind::kUniform:
      return uniform.IsValid(error, "density");
    case Kind::kBoxes:
      if (boxes.empty()) return Fail(error, "boxes: expected at least one box");
      for (size_t i = 0; i < boxes.size(); ++i) {
        if (!boxes[i].IsValid(error, "boxes[" + std::to_string(i) + "]")) return false;
      }
      return true;
    case Kind::kHotLayer:
      return hot_layer.IsValid(error, "hot_layer");
  }
  return Fail(error, "kind: unknown smoke kind");
}

const char* ToString(SmokeOptions::Kind kind) {
  switch (kind) {
    case SmokeOptions::Kind::kClear:
      return "clear";
    case SmokeOptions::Kind::kUniform:
      return "uniform";
    case SmokeOptions::Kind::kBoxes:
      return "boxes";
    case SmokeOptions::Kind::kHotLayer:
      return "hot_layer";
  }
  return "unknown";
}

std::string SmokeOptions::ToString() const {
  std::ostringstream s;
  s << millimap::ToString(kind);
  if (kind == Kind::kUniform) s << ": " << uniform.ToString();
  if (kind == Kind::kBoxes) s << ": " << boxes.size() << " boxes";
  if (kind == Kind::kHotLayer) {
    s << ": " << hot_layer.density.ToString() << " above " << hot_layer.initial_height_m
      << " m descending " << hot_layer.descent_rate_m_per_s << " m/s to " << hot_layer.min_height_m
      << " m";
  }
  return s.str();
}

}  // namespace millimap
