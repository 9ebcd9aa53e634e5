#pragma once
// Fast path of a point-cloud frame's synthesis: adds the paths straight into the range-Doppler
// cube (after both FFTs) instead of the range cube (range_domain_synthesis.h). A path's samples
// factor as base_v x s^l x z^n (channel v, loop l, sample n; PathPhasorModel::ComputeChannels),
// so under the separable windows (range_doppler.h) its range-Doppler spectrum is exactly
//   X_v[d][k] = base_v Q(d) R(k),
// Q and R the windowed DFTs of the tones s^l and z^n (window_tone_spectrum.h). Each path is added
// over +-h_k range and +-h_d Doppler bins, each from its window's envelope
// (WindowToneSpectrum::HalfWidth) for the path's peak against `tolerance` (an amplitude per
// range-Doppler cell); the Doppler window covers all D bins once 2 h_d + 1 reaches D. A weak path
// then costs V (2h_k + 1)(2h_d + 1) multiply-adds instead of the range cube's V L (2h_k + 1).
// A path whose last reflection is a layered construction (layered_range_spectra.h), and whose
// peak is at least `spectral_floor`, takes that construction's range spectrum across the chirp
// in place of R(k): its internal echoes appear behind the front echo.
// Q and R come as real taps times their windows' linear phase, split into the path's factor and
// each bin's (WindowToneSpectrum::Amplitudes, TonePhase, BinPhases): no phase recurrence per bin.
// The bins' factors are folded into the path's taps, not applied to the cube once per cell: on
// RadarHD's 512 x 64 x 12 cube that pass cost more than the path's few taps.
// The sums run over planes [range bin][Doppler bin][channel] (synthesis_planes.h), so the update
// of a range bin is one contiguous multiply-add over its Doppler bins and channels.

#include <vector>

#include "sim/radar/config/radar_config.h"
#include "sim/radar/detection/range_doppler.h"
#include "sim/radar/synthesis/layered_range_spectra.h"
#include "sim/radar/tracer/radar_path.h"

namespace millimap {

struct LayeredSynthesis {
  const LayeredRangeSpectra* spectra = nullptr;  // null: every path at its carrier gain
  double spectral_floor = 0;  // peak amplitude (as `tolerance`) from which a path gets its spectrum
};

// Adds the windowed range-Doppler spectra of `paths` to `cube` (after RangeDopplerProcessor::
// RangeFft and DopplerFft). `max_range_half_width` bounds the range bins of a carrier-gain path.
void AddPathRangeDopplerSpectra(const RadarConfig& config, const std::vector<RadarPath>& paths,
                                RangeDopplerCube* cube, double tolerance,
                                const LayeredSynthesis& layered = {},
                                int max_range_half_width = 24);

}  // namespace millimap
