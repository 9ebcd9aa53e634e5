#pragma once
// Angle of arrival from the virtual array, as TI's demo does it: an FFT over the azimuth row of
// the virtual array (zero-padded to angle_fft_size), and elevation from the phase difference
// between the elevated row and the azimuth row at the azimuth peak.
//
// Virtual element k of the azimuth row sits at y = y0 - k half wavelengths. A far-field return from
// direction u gives it the phase exp(+j pi kappa u_y k) (see if_synthesis.h; kappa = f_c / f0
// because positions are in half wavelengths at the start frequency f0 and the carrier at the middle
// of the ADC window is f_c). The FFT X[m] = sum_k s_k exp(-j 2 pi k m / M) peaks at
// pi kappa u_y = 2 pi m / M, so u_y = 2 m / (M kappa), m wrapped to [-M/2, M/2) (TI,
// "Introduction to mmWave Sensing: FMCW Radars", SWRA553: theta = asin(lambda omega / (2 pi d))
// with d = lambda / 2).
// Elevation: the elevated row (dz half wavelengths up) adds exp(-j pi kappa u_z dz); on the
// AWR1443 both rows have the same centroid in k, so arg(E(m) conj(A(m))) = -pi kappa u_z dz.
// TDM-MIMO: the TX of slot s fires s T_chirp after slot 0, so a target at Doppler frequency nu adds
// exp(j 2 pi nu s T_chirp) to its channels; Estimate removes it first (TI's Doppler compensation).

#include <complex>
#include <vector>

#include "sim/radar/config/radar_config.h"
#include "sim/radar/detection/fft.h"
#include "sim/radar/synthesis/if_synthesis.h"

namespace millimap {

struct AngleEstimate {
  double u_y = 0;          // direction cosine toward +y (left)
  double u_z = 0;          // direction cosine toward +z (up); 0 without an elevated row
  double power_fraction = 1;  // peak power relative to the strongest peak of the cell
};

class AngleEstimator {
 public:
  explicit AngleEstimator(const RadarConfig& config);

  // `values[v]` is the range-Doppler value of virtual channel v (cube order) at one cell whose
  // Doppler frequency is `doppler_hz` (as measured: nu). Returns the azimuth peaks at or above
  // multi_peak_fraction of the strongest, strongest first.
  std::vector<AngleEstimate> Estimate(const std::vector<std::complex<float>>& values,
                                      double doppler_hz) const;

  // Normalised azimuth array response |AF|^2 in [0, 1] of the azimuth row between directions
  // with direction cosines u1 and u2 (for labelling detections with their dominant path).
  double ArrayResponse(double u1, double u2) const;

  bool has_elevation() const { return !elevation_index_.empty(); }

 private:
  std::vector<VirtualChannel> channels_;
  std::vector<int> azimuth_channel_, azimuth_index_;      // channel and its k, azimuth row
  std::vector<double> azimuth_weight_;                    // channels of the azimuth row at each k
  std::vector<int> elevation_channel_, elevation_index_;  // the same for the elevated row
  double elevation_dz_ = 0;  // half wavelengths
  double kappa_ = 1;
  double chirp_time_ = 0;
  double multi_peak_fraction_ = 0.5;
  Fft fft_;
};

}  // namespace millimap
