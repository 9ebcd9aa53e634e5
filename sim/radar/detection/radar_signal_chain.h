#pragma once
// The radar's signal chain for one frame, from propagation paths to labelled points, like TI's
// xWR14xx mmWave demo: IF synthesis (if_synthesis.h; for frames, the paths go straight into the
// range-Doppler bins, range_doppler_synthesis.h), range and Doppler FFTs and the detection matrix
// (range_doppler.h), CFAR in range and, where the .cfg asks for it, in Doppler (cfar.h), peak
// grouping, angle FFT (angle_estimation.h), x/y/z, radial velocity, SNR, and the sensing-radius
// cut.
//
// Peak grouping (TI's xWR14xx demo, detection-matrix scheme): a detected cell is kept only when
// it is a local maximum of the detection matrix among its neighbours, along range, Doppler or
// both as enabled (8 neighbours with both; range not wrapped, Doppler wrapped).
// Labels, from the paths (the simulator knows them): path p brings the point at cell (k, d) and
// azimuth direction cosine u the power share
//   s_p = P_p |R(k - k_p)|^2 |Q(d - d_p)|^2 AF(u_p, u)
// (P_p after the IF filters, R and Q the range and Doppler windows' tone spectra normalised to 1
// at their peaks, k_p = length / 2 / bin size, d_p its Doppler bin, AF the azimuth array's
// normalised response, angle_estimation.h), over the paths within the windows' main lobes. The
// point is a ghost when the paths of two or more bounces bring most of it (sum of their s_p over
// half the total; the shares add as powers, interference left out), and takes bounces, element
// and class from the path of the largest share. A point no path reaches (noise) has bounces 0.

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/radar/config/radar_config.h"
#include "sim/radar/detection/angle_estimation.h"
#include "sim/radar/detection/radar_detections.h"
#include "sim/radar/detection/range_azimuth_image.h"
#include "sim/radar/detection/range_doppler.h"
#include "sim/radar/synthesis/if_synthesis.h"
#include "sim/radar/synthesis/layered_range_spectra.h"
#include "sim/radar/tracer/radar_path.h"

namespace millimap {

// One detected range-Doppler cell, after both CFAR passes and peak grouping.
struct CellDetection {
  int range_bin = 0;
  int doppler_bin = 0;        // unsigned FFT index, 0 .. D - 1
  float log2_magnitude = 0;   // D at the cell
  float noise_log2 = 0;       // range-CFAR noise estimate
};

// Thread CPU seconds of a frame's signal chain, stage by stage (ProcessFrame), summed over the
// frames it is passed to.
struct SignalChainTiming {
  double noise_s = 0;      // the thermal noise's ADC samples (AddThermalNoise)
  double noise_fft_s = 0;  // their range and Doppler FFTs
  double paths_s = 0;      // the paths into the range-Doppler cube (AddPathRangeDopplerSpectra)
  double detection_s = 0;  // channels' sum, CFAR, peak grouping, angles, labels
  double image_s = 0;      // the range-azimuth image, when it is on
  double synthesis_s() const { return noise_s + noise_fft_s + paths_s; }
  double total_s() const { return synthesis_s() + detection_s + image_s; }
  SignalChainTiming& operator+=(const SignalChainTiming& o);
};

class RadarSignalChain {
 public:
  // `config` must be valid (RadarConfig::IsValid); throws InputError otherwise.
  explicit RadarSignalChain(const RadarConfig& config);

  // Synthesises the frame from `paths` with noise seeded by `seed` and processes it: the noise as
  // ADC samples (AddThermalNoise), range- and Doppler-transformed, plus the paths added straight
  // into the range-Doppler bins (AddPathRangeDopplerSpectra); the points equal those of
  // Process(SynthesizeFrame(...)). Its range_profile is left empty: RangeProfile() gives it.
  // With `layered` (may be null), paths off layered constructions take their spectra across the
  // chirp from -20 dB cell SNR up (layered_range_spectra.h). With
  // config.range_azimuth_image.enabled, the frame's range_azimuth_image is RadarHD's image of
  // the same paths and noise (range_azimuth_image.h), stamped 0. `timing` (may be null) gets
  // each stage's thread CPU time added.
  RadarDetections ProcessFrame(const std::vector<RadarPath>& paths, uint64_t seed,
                               const LayeredRangeSpectra* layered = nullptr,
                               SignalChainTiming* timing = nullptr) const;
  // Processes given ADC data; `paths` (may be empty) only labels the points.
  RadarDetections Process(const AdcCube& adc, const std::vector<RadarPath>& paths) const;
  // The range profile alone (RangeDopplerProcessor::RangeProfile) of a synthesised frame.
  std::vector<float> RangeProfile(const std::vector<RadarPath>& paths, uint64_t seed) const;
  // The range-FFT cube of a synthesised frame: noise plus the paths' range spectra
  // (AddPathRangeSpectra), equal to RangeFft(SynthesizeFrame(...)) to 1e-4.
  RangeDopplerCube SynthesizeRangeCube(const std::vector<RadarPath>& paths, uint64_t seed) const;
  // The range-Doppler cube of a synthesised frame, as ProcessFrame makes it.
  RangeDopplerCube SynthesizeRangeDopplerCube(const std::vector<RadarPath>& paths, uint64_t seed,
                                              const LayeredRangeSpectra* layered = nullptr) const;
  // Range profile, Doppler FFT, detection, angles and labels on a range-FFT cube.
  RadarDetections ProcessRangeCube(RangeDopplerCube cube,
                                   const std::vector<RadarPath>& paths) const;
  // Detection, angles and labels on a range-Doppler cube (no range profile).
  RadarDetections ProcessRangeDopplerCube(const RangeDopplerCube& cube,
                                          const std::vector<RadarPath>& paths) const;

  // SNR of `path` alone in its range-Doppler cell, linear: P_rx |H|^2 / (k T fs F) times the
  // coherent gains of both windowed FFTs, N (sum w)^2 / (N sum w^2) each (the radar equation's
  // SNR), H the IF filter chain at the path's beat frequency.
  double CellSnr(const RadarPath& path) const;
  // The most CellSnr a path of |gain| = 1 can have: at boresight both ways, unfiltered.
  double MaxCellSnrPerUnitGain() const;

  // CFAR (range, then Doppler) and peak grouping on a detection matrix.
  std::vector<CellDetection> DetectCells(const DetectionMatrix& matrix) const;

  const RadarConfig& config() const { return config_; }
  const RangeDopplerProcessor& range_doppler() const { return range_doppler_; }

 private:
  // Thermal noise of one frame as ADC samples (AddThermalNoise), and range-transformed.
  AdcCube NoiseAdc(uint64_t seed) const;
  RangeDopplerCube NoiseRangeCube(uint64_t seed) const;
  // `noise` range- and Doppler-transformed, plus the paths (SynthesizeRangeDopplerCube); the
  // FFTs' and the paths' times added to `timing` (may be null).
  RangeDopplerCube RangeDopplerCubeOf(const std::vector<RadarPath>& paths, const AdcCube& noise,
                                      const LayeredRangeSpectra* layered,
                                      SignalChainTiming* timing = nullptr) const;
  // Standard deviation of the thermal noise in one range bin of one chirp, sqrt(W) at the ADC.
  double RangeBinNoise() const;

  RadarConfig config_;
  RangeDopplerProcessor range_doppler_;
  AngleEstimator angles_;
  PathPhasorModel phasors_;  // received power of the paths, for the labels
  std::shared_ptr<const RangeAzimuthImager> imager_;  // null unless range_azimuth_image.enabled
  double snr_per_watt_ = 0;  // CellSnr / P_rx
  int max_range_bin_ = 0;  // last bin inside both the IF limit and the sensing radius
};

}  // namespace millimap
