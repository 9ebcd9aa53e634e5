#pragma once
// Range profiles with the layered constructions' frequency response across the chirp: the input of
// the surface classifier (milliMap's SOI, Lu et al. 2020; internal echoes by the transfer-matrix
// method of ITU-R P.2040).
//
// The frame synthesis (if_synthesis.h) gives each path one gain, the reflection at the carrier.
// A layered wall's reflection R(f) varies over the 77-81 GHz sweep: its inverse Fourier
// transform holds one echo per internal interface, delayed by the optical path 2 sum(n_i d_i) / c
// of the layers in front. So here each ADC sample n gets its own factor: with the
// instantaneous frequency of the chirp at that sample (TI, "Introduction to mmWave sensing")
//   f_n = f0 + S (t_adc_start + n / fs),
// a path's sample becomes
//   x_v[n] = A_v exp(j 2 pi c n) H(f_n),   H(f_n) = conj(R(f_n, theta) / R(f_c, theta)),
// A_v and c the channel phasor and beat cycles per sample of PathPhasorModel, R the
// transfer-matrix reflection of the path's LAST reflecting construction (ConstructionResponse,
// precomputed on the f_n grid once per construction), mixed over TE/TM as the tracer mixed it.
// (conj: the slab's exp(+j omega t) convention against the dechirped IF, where a delay turns the
// phase forward; see SpectralFactor.) Approximations (documented): only the last reflecting
// surface's spectrum is applied (for the direct echo that a surveyed surface gives, the only one);
// earlier reflections, transmissions and the roughness factor keep their carrier values; the echo's
// extra group delay inside a construction comes from R(f)'s phase slope, so it is exact for the
// last surface.
//
// The profile is TI's range profile (ti_range_profile.h): the zero-Doppler bin of the 2-D FFT
// of a radar at rest, per virtual channel, in the xWR14xx demo's fixed-point scaling; the mean
// over the channels of log2 |X|, in Q9, stored as dB = 20 log10(2) Q9 / 512. One chirp per
// channel is synthesised (slot 0 of loop 0): at rest every loop repeats it, so the Doppler
// FFT's zero bin is the chirp's range FFT times (2/N) sum_l w_l, and its thermal noise (drawn
// from the seed, if_synthesis.h) is one chirp's times (2/N) sqrt(sum_l w_l^2).

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/materials/construction_response.h"
#include "sim/radar/config/radar_config.h"
#include "sim/radar/detection/fft.h"
#include "sim/radar/synthesis/if_synthesis.h"
#include "sim/radar/synthesis/ti_range_profile.h"
#include "sim/radar/tracer/path_tracer.h"
#include "sim/scene/embree/embree_scene.h"

namespace millimap {

struct RangeProfileOptions {
  PathTracerOptions tracer;    // how paths are found
  bool spectral = true;        // apply each path's reflection spectrum (false: carrier gain only)
  bool thermal_noise = true;   // add the receiver's thermal noise before the FFT
  // Cost gates, relative to the thermal noise of one zero-Doppler bin of the profile (rms, after
  // both windows), on a path's peak bin amplitude |A| sum w (carrier gain):
  // dB: paths below this get the carrier gain only: their internal echoes (weaker than the
  // front echo unless R(f_c) sits in a notch) stay far under the floor.
  double spectral_min_snr_db = -20.0;
  // dB: paths below this are left out when thermal noise is on (as the signal chain does, 40 dB
  // under the floor: nothing they add can be seen).
  double min_path_snr_db = -40.0;
  // dB: paths more than this below the frame's strongest path also get the carrier gain only
  // (their internal echoes lie under the strongest echoes' sidelobes and skirts in most bins).
  // The cost gate that matters in a room: most of its thousands of diffuse paths fall here.
  double spectral_dynamic_range_db = 40.0;
  // dB: paths within this of the strongest get R(f_n) computed exactly at their incidence; the
  // weaker ones (thousands of diffuse returns) take it from a per-construction table at the
  // nearest tabulated incidence angle (step below; the phase of a gap of depth d swings by
  // 2 k d sin(theta) per rad, 0.15 rad per 0.05 deg of error for a 75 mm cavity at 45 deg,
  // zero at normal incidence).
  double exact_spectral_range_db = 10.0;
  double spectral_table_step_deg = 0.1;  // deg; table memory 8 bytes x 2 pol x samples per step
  // dBm at the ADC of a full-scale tone (TiRangeProfileScaling::adc_full_scale_dbm, cited there).
  double adc_full_scale_dbm = 1.0;

  bool IsValid(std::string* error) const;
};

class RangeProfileSimulator {
 public:
  // Everything passed in must outlive the simulator. InputError on invalid options or config,
  // or when a construction of the scene is unknown or invalid over the chirp's frequencies.
  RangeProfileSimulator(const EmbreeScene& scene, const ConstructionLibrary& library,
                        const RadarConfig& config, const RangeProfileOptions& options);

  // The profile (RangeFftSize() bins, dB as above) of a radar at `world_T_sensor`, at rest.
  // Thermal noise from `seed`. Thread-safe.
  std::vector<float> Profile(const Eigen::Isometry3d& world_T_sensor, uint64_t seed) const;
  // The same from given paths (the paths' last_reflection picks the spectra).
  std::vector<float> ProfileOfPaths(const std::vector<RadarPath>& paths, uint64_t seed) const;

  // f_n of every ADC sample, Hz.
  const std::vector<double>& sample_frequencies_hz() const { return frequencies_; }
  const RadarConfig& config() const { return config_; }
  const RadarPathTracer& tracer() const { return tracer_; }
  double range_bin_m() const { return config_.RangeBinSize(); }

 private:
  // H(f_n) of `path` into `h` (num samples); false when the path carries no spectrum.
  // `exact`: evaluate the transfer matrix at the path's incidence, else use the table.
  bool SpectralFactor(const RadarPath& path, bool exact, std::vector<std::complex<double>>* h,
                      std::vector<std::complex<double>>* scratch) const;

  RadarConfig config_;         // frame.loops = 1: one chirp per channel
  PathPhasorModel phasors_;    // of config_
  RangeProfileOptions options_;
  RadarPathTracer tracer_;
  std::vector<double> frequencies_;
  std::vector<ConstructionResponse> responses_;  // by TriangleMesh construction index
  int table_angles_ = 0;
  // [construction][angle][pol TE, TM][sample]: R(f_n) at angle i * step
  std::vector<std::vector<std::complex<float>>> tables_;
  Fft fft_;
  std::vector<float> window_;
  TiRangeProfileScaling scaling_;
  double window_sum_ = 0;          // sum w: a tone's peak bin gain
  // The chirp's signal is multiplied by this before the noise is added: the Doppler window's
  // coherent gain over its noise gain, sum_l w_l / sqrt(sum_l w_l^2).
  double signal_scale_ = 1;
  double output_scale_ = 1;        // range-FFT output (sqrt(W)) to X2 codes, after signal_scale_
  // rms thermal noise of one zero-Doppler bin relative to a chirp's signal: sqrt(W) at the ADC.
  double bin_noise_amplitude_ = 0;
};

}  // namespace millimap
