#include "sim/scene/generator/floor_layout.h"

namespace millimap {

std::string CmRect::ToString() const {
  return "[" + std::to_string(x0) + ", " + std::to_string(x1) + "] x [" + std::to_string(y0) +
         ", " + std::to_string(y1) + "] cm";
}

const char* ToString(SpaceKind kind) {
  switch (kind) {
    case SpaceKind::kCorridor:
      return "corridor";
    case SpaceKind::kRoom:
      return "room";
    case SpaceKind::kAtrium:
      return "atrium";
    case SpaceKind::kLift:
      break;
  }
  return "lift";
}

int FloorLayout::Add(SpaceKind kind, const CmRect& rect, int door_to) {
  spaces.push_back(Space{kind, rect, door_to});
  return static_cast<int>(spaces.size()) - 1;
}

double FloorLayout::SpaceAreaM2() const {
  double area = 0;
  for (const Space& space : spaces) area += space.rect.AreaM2();
  return area;
}

}  // namespace millimap
