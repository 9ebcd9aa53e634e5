#pragma once
// The windowed range spectra of layered constructions across the chirp, for the point-cloud
// frames' range-Doppler synthesis (range_doppler_synthesis.h).
//
// A path's carrier gain holds its last reflection r(f_c) (radar_path.h). A layered wall's R(f)
// varies over the sweep: its inverse transform holds one echo per internal interface, delayed by
// the layers in front (ITU-R P.2040 transfer matrices, sim/materials). As in the range profiles
// (range_profile_simulator.h), ADC sample n of such a path carries
//   H_n = conj(R(f_n, theta) / r(f_c)),  f_n = f0 + S (t_adc_start + n / fs),
// R mixed over TE/TM as the tracer mixed it (conj: the slab's exp(+j omega t) convention against
// the dechirped IF). Its windowed range spectrum is exactly
//   Y(k) = sum_n w_n H_n z^n W^{kn} = U(k - c K) / conj(r(f_c)),
//   U(nu) = sum_n w_n conj(R(f_n)) e^{-j 2 pi nu n / K}   (te R_TE + (1 - te) R_TM),
// c the path's beat cycles per sample. U, the DTFT of N windowed samples, is smooth once its
// linear phase e^{-j pi (N - 1) nu / K} (the window's centre) is taken out: it is tabulated so,
// per construction, polarisation and incidence angle (0.1 degree steps), at 1/8 bin over the bins
// the echoes reach, from one zero-padded FFT of 8 K points, and interpolated linearly in both
// (about 0.2 % of the peak; the echo phase of a 75 mm cavity turns 0.3 rad per 0.1 degree at 45
// degrees). Only constructions whose R(f) moves by more than 1e-3 of r(f_c) across the chirp
// get tables; for the others the carrier gain is exact to that.
// Approximations, as in the range profiles: only the last reflection's spectrum is applied;
// earlier reflections, transmissions and the roughness factor keep their carrier values.

#include <complex>
#include <string>
#include <vector>

#include "sim/radar/config/radar_config.h"
#include "sim/radar/tracer/radar_path.h"
#include "sim/scene/model/construction.h"

namespace millimap {

class LayeredRangeSpectra {
 public:
  // Bins of U tabulated around nu = 0, below and above (later echoes lie above).
  static constexpr int kBinsBelow = 12;
  static constexpr int kBinsAbove = 20;

  // One set of tables per layered construction of `construction_names` (a TriangleMesh's),
  // computed `threads` angles at a time (the tables are the same for any count).
  // InputError when a construction is unknown or invalid over the chirp's frequencies.
  LayeredRangeSpectra(const std::vector<std::string>& construction_names,
                      const ConstructionLibrary& library, const RadarConfig& config,
                      int threads = 1);

  // Whether `reflection` (a path's last) has a spectrum to apply.
  bool Applies(const PathReflection& reflection) const;
  // The taps of Y(first + j) for j < count (bins not wrapped) of a path with last reflection
  // `reflection` and `cycles` beat cycles per sample: Y without the window's linear phase, as the
  // range window's WindowToneSpectrum splits it (window_tone_spectrum.h),
  //   Y((first + j) mod K) = TonePhase(cycles) BinPhases()[(first + j) mod K] out[j];
  // zero outside the tabulated bins. Applies() must hold.
  void Taps(const PathReflection& reflection, double cycles, int first, int count,
            std::complex<float>* out) const;

  // Narrows the bins [*first, *first + *count) of such a path to the first and last bin whose
  // |Y| may reach `amplitude`, by a bound from the tables' envelope (a bin outside is below it;
  // one inside may be too); *count is 0 when none may. No change for `amplitude` <= 0.
  void NarrowToBinsAbove(const PathReflection& reflection, double cycles, double amplitude,
                         int* first, int* count) const;

  size_t layered_constructions() const;

 private:
  static constexpr int kStepsPerBin = 8;
  static constexpr int kSamplesPerAngle = (kBinsBelow + kBinsAbove) * kStepsPerBin + 1;

  // The table row below `incidence_rad` (Taps interpolates it with the next).
  int AngleRow(double incidence_rad) const;
  // [angle][nu sample]: the largest |U| that Taps mixes at that angle row and sample (both
  // angles, both polarisations, this sample and the next).
  std::vector<float> EnvelopeOf(const std::vector<std::complex<float>>& table) const;

  int bins_ = 0;           // K
  int samples_ = 0;        // N
  double angle_step_ = 0;  // rad
  int angles_ = 0;
  // [construction] -> [angle][nu sample][pol TE, TM], empty for a non-layered construction: the
  // order Taps reads them, both polarisations of a sample side by side.
  std::vector<std::vector<std::complex<float>>> tables_;
  std::vector<std::vector<float>> envelopes_;  // [construction] -> EnvelopeOf its table, or empty
};

}  // namespace millimap
