#pragma once
// Fast synthesis of a frame's range cube (range profiles; point-cloud frames use the
// range-Doppler synthesis, range_doppler_synthesis.h): adds the paths straight into the range-FFT
// domain instead of summing them sample by sample and transforming (equal to 1e-4, see the tests).
//
// Each channel-and-loop row of a path is a beat tone A z^n; its windowed range FFT is the exact
// tone spectrum of the range window (window_tone_spectrum.h), whose sidelobes 24 bins from the
// peak are far below 1e-4 of it, so each path is added over +-half_width bins around its beat bin.
// The cost is rows x paths x (2 half_width + 1) complex multiply-adds, against
// rows x paths x N for the time-domain product of SynthesizeFast plus the range FFTs.
// With `tolerance` > 0 (an amplitude per bin, sqrt(W)), a weak path is added over fewer bins:
// each path gets the smallest half width (at least 2, at most half_width_bins) beyond which the
// window's spectrum envelope times |A| (sum w) is under the tolerance.
// The signal chain sets it 40 dB below the thermal noise of a bin, where leaving the rest out
// changes nothing that can be detected; the many weak diffuse paths of a traced scene then cost
// a few bins each.
// The spectra are summed bin-major into split real and imaginary planes, so the per-bin update
// of all rows is one contiguous multiply-add that the compiler vectorises, and added into the
// cube at the end.

#include <vector>

#include "sim/radar/config/radar_config.h"
#include "sim/radar/detection/range_doppler.h"
#include "sim/radar/tracer/radar_path.h"

namespace millimap {

// Adds the windowed range spectra of `paths` to `cube` (as RangeDopplerProcessor::RangeFft
// makes it: [channel][loop][range bin], not yet Doppler-transformed).
void AddPathRangeSpectra(const RadarConfig& config, const std::vector<RadarPath>& paths,
                         RangeDopplerCube* cube, int half_width_bins = 24,
                         double tolerance = 0);

}  // namespace millimap
