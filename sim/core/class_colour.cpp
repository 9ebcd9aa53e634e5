#include "sim/core/class_colour.h"

namespace millimap {

cv::Vec3b ClassColour(SemanticClass c) {
  switch (c) {
    case SemanticClass::kWall: return {40, 40, 40};     // near black
    case SemanticClass::kDoor: return {30, 105, 210};   // brown-orange
    case SemanticClass::kGlass: return {230, 180, 40};  // light blue
    case SemanticClass::kLift: return {40, 40, 220};    // red
    case SemanticClass::kOther: break;
  }
  return {60, 170, 60};  // green
}

}  // namespace millimap
