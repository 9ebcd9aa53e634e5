#pragma once
// The radar's output: detected points of one frame, in the TI demo's terms (x, y, z, radial
// velocity, SNR), plus labels that only a simulation knows, taken from the dominant path of the
// detection's cell.

#include <cstdint>
#include <string>
#include <vector>

#include "sim/scene/semantic_class.h"

namespace millimap {

struct RadarPoint {
  float x = 0, y = 0, z = 0;  // sensor frame (x forward, y left, z up), m
  float velocity = 0;         // radial velocity, positive receding (TI convention), m/s
  float snr_db = 0;           // peak over the CFAR noise estimate, dB
  int range_bin = 0;          // range-FFT bin of the detection
  int doppler_bin = 0;        // Doppler bin, signed (-D/2 .. D/2 - 1)
  // Simulation-only labels from the dominant path (bounces 0: no path explains the detection,
  // i.e. a noise false alarm).
  bool is_ghost = false;      // bounces >= 2 (multipath)
  int bounces = 0;
  uint32_t element = 0;       // RadarPath::last_element
  SemanticClass semantic_class = SemanticClass::kOther;

  std::string ToString() const;
};

struct RadarFrame {
  double time_s = 0;                // frame start time, s (set by the caller)
  std::vector<RadarPoint> points;   // within the sensing radius
  std::vector<float> range_profile; // see RangeDopplerProcessor::RangeProfile

  std::string ToString() const;
};

}  // namespace millimap
