#pragma once
// Fast path of the frame synthesis: adds the paths straight into the range-FFT domain instead of
// summing them sample by sample and transforming (the two are equal to 1e-4, see the tests).
//
// The range FFT of one beat tone x_n = A z^n (z = exp(j 2 pi c), c = cycles per sample) under the
// symmetric Hann window w_n = 1/2 - 1/4 e^{j b n} - 1/4 e^{-j b n}, b = 2 pi / (N - 1), is exactly
//   X[k] = A [ 1/2 G(z W^k) - 1/4 G(z W^k e^{jb}) - 1/4 G(z W^k e^{-jb}) ],
//   W = exp(-j 2 pi / K),  G(x) = sum_{n<N} x^n = (1 - x^N) / (1 - x)   (G(1) = N),
// for N ADC samples zero-padded to K bins. Its sidelobes fall as 1 / k^3: at 24 bins from the
// peak they are 2e-5 of it, so each path is added over +-half_width bins around its beat bin.
// The cost is rows x paths x (2 half_width + 1) complex multiply-adds, against
// rows x paths x N for the time-domain product of SynthesizeFast plus the range FFTs.
// With `tolerance` > 0 (an amplitude per bin, sqrt(W)), a weak path is added over fewer bins:
// the Hann sidelobes beyond k bins are below |A| (sum w) 2 / (pi k^3), so each path gets the
// smallest half width (at least 2, at most half_width_bins) whose bound is under the tolerance.
// The signal chain sets it 40 dB below the thermal noise of a bin, where leaving the rest out
// changes nothing that can be detected; the many weak diffuse paths of a traced scene then cost
// a few bins each.
// The spectra are summed bin-major into split real and imaginary planes, so the per-bin update
// of all rows is one contiguous multiply-add that the compiler vectorises, and added into the
// cube at the end.

#include <vector>

#include "sim/radar/radar_config.h"
#include "sim/radar/radar_path.h"
#include "sim/radar/range_doppler.h"

namespace millimap {

// Adds the windowed range spectra of `paths` to `cube` (as RangeDopplerProcessor::RangeFft
// makes it: [channel][loop][range bin], not yet Doppler-transformed).
void AddPathRangeSpectra(const RadarConfig& config, const std::vector<RadarPath>& paths,
                         RangeDopplerCube* cube, int half_width_bins = 24,
                         double tolerance = 0);

}  // namespace millimap
