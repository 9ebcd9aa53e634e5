#include "sim/scene/generator/generator_options.h"

namespace millimap {

const char* ToString(BuildingStyle style) {
  switch (style) {
    case BuildingStyle::kOffice:
      return "office";
    case BuildingStyle::kRooms:
      break;
  }
  return "rooms";
}

bool ParseBuildingStyle(const std::string& text, BuildingStyle* style) {
  for (BuildingStyle s : {BuildingStyle::kOffice, BuildingStyle::kRooms}) {
    if (text == millimap::ToString(s)) {
      *style = s;
      return true;
    }
  }
  return false;
}

bool GeneratorOptions::IsValid(std::string* error) const {
  if (floors < 1 || floors > 100) {
    if (error) *error = "key 'floors': expected 1 to 100, got " + std::to_string(floors);
    return false;
  }
  return true;
}

std::string GeneratorOptions::ToString() const {
  return std::string("GeneratorOptions{style=") + millimap::ToString(style) +
         ", floors=" + std::to_string(floors) + ", seed=" + std::to_string(seed) + "}";
}

}  // namespace millimap
