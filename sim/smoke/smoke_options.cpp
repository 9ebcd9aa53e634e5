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

bool SmokeDensity::IsValid(std::string* error, const std::string& key) const {
  if (visibility_m.has_value() == soot_density_g_m3.has_value()) {
    return Fail(error, "key '" + key + "': give exactly one of visibility_m or soot_density_g_m3");
  }
  if (visibility_m && !(*visibility_m > 0 && std::isfinite(*visibility_m))) {
    return Fail(error, "key '" + key + ".visibility_m': expected a visibility > 0 m");
  }
  if (soot_density_g_m3 && !(*soot_density_g_m3 >= 0 && std::isfinite(*soot_density_g_m3))) {
    return Fail(error, "key '" + key + ".soot_density_g_m3': expected a density >= 0 g/m^3");
  }
  if (!(mass_extinction_m2_per_g > 0 && std::isfinite(mass_extinction_m2_per_g))) {
    return Fail(error, "key '" + key + ".mass_extinction_m2_per_g': expected a value > 0 m^2/g");
  }
  return true;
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

bool SmokeBoxOptions::IsValid(std::string* error, const std::string& key) const {
  for (int i = 0; i < 3; ++i) {
    if (!(size[i] > 0 && std::isfinite(size[i]))) {
      return Fail(error, "key '" + key + ".size': expected three edge lengths > 0 m");
    }
    if (!std::isfinite(center[i])) {
      return Fail(error, "key '" + key + ".center': expected three finite numbers (m)");
    }
  }
  return density.IsValid(error, key + ".density");
}

bool HotLayerOptions::IsValid(std::string* error, const std::string& key) const {
  if (!std::isfinite(initial_height_m)) {
    return Fail(error, "key '" + key + ".initial_height_m': expected a finite height (m)");
  }
  if (!(descent_rate_m_per_s >= 0 && std::isfinite(descent_rate_m_per_s))) {
    return Fail(error, "key '" + key + ".descent_rate_m_per_s': expected a rate >= 0 m/s");
  }
  if (!(min_height_m <= initial_height_m)) {
    return Fail(error, "key '" + key + ".min_height_m': expected <= initial_height_m");
  }
  if (!(transition_m > 0 && std::isfinite(transition_m))) {
    return Fail(error, "key '" + key + ".transition_m': expected a thickness > 0 m");
  }
  return density.IsValid(error, key + ".density");
}

bool SmokeOptions::IsValid(std::string* error) const {
  switch (kind) {
    case Kind::kClear:
      return true;
    case Kind::kUniform:
      return uniform.IsValid(error, "density");
    case Kind::kBoxes:
      if (boxes.empty()) return Fail(error, "key 'boxes': expected at least one box");
      for (size_t i = 0; i < boxes.size(); ++i) {
        if (!boxes[i].IsValid(error, "boxes[" + std::to_string(i) + "]")) return false;
      }
      return true;
    case Kind::kHotLayer:
      return hot_layer.IsValid(error, "hot_layer");
  }
  return Fail(error, "key 'kind': unknown smoke kind");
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
