#pragma once
// Fast synthesis of single chirps' range spectra under a rectangular window (RadarHD's range
// FFT, range_azimuth_image.h): each path's tone A z^n on channel v of loop l has the exact
// spectrum base_v s^l G(c - k / K), G the Dirichlet kernel of N samples
// (window_tone_spectrum.h with the rectangular window), added over the bins around its peak
// that its envelope needs to stay under `tolerance` (all K where it must). As the range-Doppler
// pass (range_doppler_synthesis.h), each path adds real taps, its kernel's amplitudes, times one
// complex coefficient per channel, and the bins' factor of the linear phase multiplies the sum once
// per bin.

#include <complex>
#include <vector>

#include "sim/radar/config/radar_config.h"
#include "sim/radar/detection/cosine_window.h"
#include "sim/radar/tracer/radar_path.h"

namespace millimap {

constexpr CosineWindow kRectangularWindow{1.0, 0.0, 0.0};

// Adds to `spectra` ([i][bin], i indexing `channels`, RangeFftSize() bins each) the range
// spectra of loop `loop` of the cube channels `channels` of `paths`.
void AddPathChirpSpectra(const RadarConfig& config, const std::vector<RadarPath>& paths,
                         const std::vector<int>& channels, int loop, double tolerance,
                         std::vector<std::complex<float>>* spectra);

}  // namespace millimap
