#pragma once
// Physical constants (CODATA 2018 exact values), SI units.

namespace millimap {

inline constexpr double kSpeedOfLight = 299792458.0;  // m/s
inline constexpr double kBoltzmann = 1.380649e-23;    // J/K

}  // namespace millimap
