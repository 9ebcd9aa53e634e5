#pragma once
// Options of the procedural building generator (GenerateBuilding in building_generator.h).

#include <cstdint>
#include <string>

namespace millimap {

// A family of buildings whose layouts differ clearly from the other's, so that "unseen floor"
// (same building) and "unseen building" (other style or seed) splits mean something.
enum class BuildingStyle {
  kOffice,  // ~275 m^2 a floor: offices around a ring corridor, glazed atrium, lift core
  kRooms,   // ~200 m^2 a floor: rooms and suites off a corridor spine, stud walls, clutter
};

const char* ToString(BuildingStyle style);
// "office" or "rooms"; false for anything else.
bool ParseBuildingStyle(const std::string& text, BuildingStyle* style);

struct GeneratorOptions {
  BuildingStyle style = BuildingStyle::kOffice;  // layout family
  int floors = 4;                                // number of floors, 1 to 100
  uint64_t seed = 0;  // every draw comes from millimap::Random streams of this seed

  // True when the options can be used; otherwise `error` names the bad key.
  bool IsValid(std::string* error) const;
  std::string ToString() const;
};

}  // namespace millimap
