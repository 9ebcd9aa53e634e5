#include "sim/radar/detection/radar_signal_chain.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/core/error.h"
#include "sim/core/thread_cpu_time.h"
#include "sim/radar/detection/cfar.h"
#include "sim/radar/synthesis/range_domain_synthesis.h"
#include "sim/radar/synthesis/range_doppler_synthesis.h"
#include "sim/radar/synthesis/window_tone_spectrum.h"

namespace millimap {
namespace {

int Signed(int bin, int size) { return bin < size / 2 ? bin : bin - size; }

double CyclicDistance(double a, double b, int size) {
  double d = std::fmod(std::abs(a - b), size);
  return std::min(d, size - d);
}

}  // namespace

RadarSignalChain::RadarSignalChain(const RadarConfig& config)
    : config_(RequireValid(config)), range_doppler_(config_), angles_(config_), phasors_(config_) {
  if (config_.range_azimuth_image.enabled) {
    imager_ = std::make_shared<const RangeAzimuthImager>(config_);
  }
  const double limit = std::min(config_.MaxRange(), config_.sensing_radius_m);
  max_range_bin_ = std::min(config_.RangeFftSize() - 1,
                            static_cast<int>(std::ceil(limit / config_.RangeBinSize())));
  const std::vector<float>& w_r = range_doppler_.range_window();
  const std::vector<float>& w_d = range_doppler_.doppler_window();
  snr_per_watt_ =
      w_r.size() * WindowSnrGain(w_r) * w_d.size() * WindowSnrGain(w_d) / config_.NoisePowerW();
}

double RadarSignalChain::CellSnr(const RadarPath& path) const {
  return phasors_.FilteredPowerW(path) * snr_per_watt_;
}

double RadarSignalChain::MaxCellSnrPerUnitGain() const {
  const double g0 = std::pow(10.0, config_.antenna.boresight_gain_dbi / 10.0);
  return config_.TxPowerW() * g0 * g0 * snr_per_watt_;
}

std::vector<CellDetection> RadarSignalChain::DetectCells(const DetectionMatrix& m) const {
  std::vector<CellDetection> cells;
  const int num_k = m.range_bins, num_d = m.doppler_bins;
  const float doppler_threshold = static_cast<float>(config_.cfar_doppler.threshold_ti / 512.0);
  for (int d = 0; d < num_d; ++d) {
    const float* row = &m.log2_magnitude[size_t(d) * num_k];
    const CfarLineResult range = CfarLine(row, num_k, 1, config_.cfar_range);
    for (int k = 1; k <= max_range_bin_; ++k) {
      if (!range.detected[k]) continue;
      const float value = row[k];
      if (config_.cfar_doppler.enabled) {
        const float noise = CfarNoise(&m.log2_magnitude[k], num_d, num_k, d, config_.cfar_doppler);
        if (!(value > noise + doppler_threshold)) continue;
      }
      if (config_.processing.peak_grouping) {
        bool is_peak = true;
        const int reach_d = config_.processing.peak_grouping_doppler ? 1 : 0;
        const int reach_k = config_.processing.peak_grouping_range ? 1 : 0;
        for (int dd = -reach_d; dd <= reach_d && is_peak; ++dd) {
          for (int dk = -reach_k; dk <= reach_k && is_peak; ++dk) {
            if (dd == 0 && dk == 0) continue;
            const int kk = k + dk;
            if (kk < 0 || kk >= num_k) continue;
            const float neighbour = m.at((d + dd + num_d) % num_d, kk);
            // Strictly greater on one side, so two equal neighbours give one peak.
            is_peak = (dd > 0 || (dd == 0 && dk > 0)) ? value >= neighbour : value > neighbour;
          }
        }
        if (!is_peak) continue;
      }
      cells.push_back({k, d, value, range.noise[k]});
    }
  }
  return cells;
}

RadarDetections RadarSignalChain::Process(const AdcCube& adc,
                                          const std::vector<RadarPath>& paths) const {
  return ProcessRangeCube(range_doppler_.RangeFft(adc), paths);
}

double RadarSignalChain::RangeBinNoise() const {
  double sum_w2 = 0;
  for (float w : range_doppler_.range_window()) sum_w2 += double(w) * w;
  return std::sqrt(config_.NoisePowerW() * std::pow(10.0, config_.profile.rx_gain_db / 10.0) *
                   sum_w2);
}

AdcCube RadarSignalChain::NoiseAdc(uint64_t seed) const {
  AdcCube noise(config_.NumVirtual(), config_.frame.loops, config_.profile.adc_samples);
  AddThermalNoise(config_, seed, &noise);
  return noise;
}

RangeDopplerCube RadarSignalChain::NoiseRangeCube(uint64_t seed) const {
  return range_doppler_.RangeFft(NoiseAdc(seed));
}

RangeDopplerCube RadarSignalChain::SynthesizeRangeCube(const std::vector<RadarPath>& paths,
                                                       uint64_t seed) const {
  RangeDopplerCube cube = NoiseRangeCube(seed);
  // Paths are added over as many bins as keeps their truncated sidelobes 40 dB below the noise
  // of a bin: sigma_bin = sqrt(k T fs F * RX gain * sum w^2).
  AddPathRangeSpectra(config_, paths, &cube, 24, 1e-2 * RangeBinNoise());
  return cube;
}

RangeDopplerCube RadarSignalChain::SynthesizeRangeDopplerCube(
    const std::vector<RadarPath>& paths, uint64_t seed, const LayeredRangeSpectra* layered) const {
  return RangeDopplerCubeOf(paths, NoiseAdc(seed), layered);
}

RangeDopplerCube RadarSignalChain::RangeDopplerCubeOf(const std::vector<RadarPath>& paths,
                                                      const AdcCube& noise,
                                                      const LayeredRangeSpectra* layered,
                                                      SignalChainTiming* timing) const {
  const double t0 = timing != nullptr ? ThreadCpuSeconds() : 0;
  RangeDopplerCube cube = range_doppler_.RangeFft(noise);
  range_doppler_.DopplerFft(&cube);
  const double t1 = timing != nullptr ? ThreadCpuSeconds() : 0;
  // The same truncation as SynthesizeRangeCube's: the left-out sidelobes are coherent over the
  // loops, so its tolerance grows by the Doppler window's sum, as the paths' peaks do.
  double doppler_sum = 0, doppler_sum2 = 0;
  for (float w : range_doppler_.doppler_window()) {
    doppler_sum += w;
    doppler_sum2 += double(w) * w;
  }
  // Spectra from -20 dB SNR in the cell (rms noise sigma_bin sqrt(sum w_d^2)), the range
  // profiles' gate (range_profile_simulator.h): a weaker path's internal echoes (weaker still
  // where the front echo dominates) lie far under the noise.
  LayeredSynthesis spectral;
  spectral.spectra = layered;
  spectral.spectral_floor = 0.1 * RangeBinNoise() * std::sqrt(doppler_sum2);
  AddPathRangeDopplerSpectra(config_, paths, &cube, 1e-2 * RangeBinNoise() * doppler_sum, spectral);
  if (timing != nullptr) {
    timing->noise_fft_s += t1 - t0;
    timing->paths_s += ThreadCpuSeconds() - t1;
  }
  return cube;
}

RadarDetections RadarSignalChain::ProcessRangeCube(RangeDopplerCube cube,
                                                   const std::vector<RadarPath>& paths) const {
  std::vector<float> profile = range_doppler_.RangeProfile(cube);
  range_doppler_.DopplerFft(&cube);
  RadarDetections frame = ProcessRangeDopplerCube(cube, paths);
  frame.range_profile = std::move(profile);
  return frame;
}

RadarDetections RadarSignalChain::ProcessRangeDopplerCube(
    const RangeDopplerCube& cube, const std::vector<RadarPath>& paths) const {
  RadarDetections frame;
  const DetectionMatrix matrix = range_doppler_.DetectionMatrixOf(cube);
  const std::vector<CellDetection> cells = DetectCells(matrix);

  const double loop_time = config_.NumTx() * config_.ChirpTime();
  const int num_d = cube.doppler_bins;
  const double bin_size = config_.RangeBinSize();
  const double lambda_c = kSpeedOfLight / config_.CenterFrequencyHz();
  const double db_per_log2 = 20.0 * std::log10(2.0);
  std::vector<std::complex<float>> values(cube.channels);
  // Paths bucketed by whole range bin (a counting sort, in path order within a bucket), so each
  // point looks only at the buckets that can hold paths within the range window's main lobe.
  // What the label needs of a path is worked out once per frame, not once per point.
  struct LabelCandidate {
    double range_bin;    // half the path length, in range bins
    double doppler_bin;  // its Doppler, in Doppler bins
    double power;        // received power after the IF filters, W
    double arrival_y;    // direction cosine of the arrival
    const RadarPath* path;
  };
  const int num_k = cube.range_bins;
  const WindowToneSpectrum& range_tone =
      WindowToneSpectrum::Shared(kRangeWindow, config_.profile.adc_samples, num_k, 24);
  const WindowToneSpectrum& doppler_tone =
      WindowToneSpectrum::Shared(kDopplerWindow, config_.frame.loops, num_d, num_d / 2);
  // Main lobes: the first nulls of the windows, 3 (Blackman) and 2 (Hann) DFT bins of N points,
  // in K-point bins.
  const double range_lobe = 3.0 * num_k / config_.profile.adc_samples;
  const double doppler_lobe = 2.0 * num_d / config_.frame.loops;
  const int lobe_bins = static_cast<int>(std::ceil(range_lobe));
  auto bucket_of = [&](const RadarPath& path) {
    return std::clamp(static_cast<int>(std::floor(0.5 * path.length_m / bin_size)), 0, num_k);
  };
  std::vector<size_t> bucket_start(num_k + 2, 0);
  std::vector<LabelCandidate> by_bin(paths.size());
  for (const RadarPath& path : paths) ++bucket_start[bucket_of(path) + 1];
  for (int b = 0; b <= num_k; ++b) bucket_start[b + 1] += bucket_start[b];
  {
    std::vector<size_t> fill(bucket_start.begin(), bucket_start.end() - 1);
    for (const RadarPath& path : paths) {
      by_bin[fill[bucket_of(path)]++] = {0.5 * path.length_m / bin_size,
                                         -path.doppler_hz * num_d * loop_time,
                                         phasors_.FilteredPowerW(path), path.arrival.y(), &path};
    }
  }
  const double range_peak = range_tone.window_sum(), doppler_peak = doppler_tone.window_sum();
  for (const CellDetection& cell : cells) {
    const int d_signed = Signed(cell.doppler_bin, num_d);
    const double nu = d_signed / (num_d * loop_time);  // measured Doppler frequency, Hz
    for (int v = 0; v < cube.channels; ++v)
      values[v] = cube.at(v, cell.doppler_bin, cell.range_bin);
    const double range = cell.range_bin * bin_size;
    if (range > config_.sensing_radius_m) continue;
    for (const AngleEstimate& angle : angles_.Estimate(values, nu)) {
      RadarPoint p;
      const double u_x =
          std::sqrt(std::max(0.0, 1.0 - angle.u_y * angle.u_y - angle.u_z * angle.u_z));
      p.x = static_cast<float>(range * u_x);
      p.y = static_cast<float>(range * angle.u_y);
      p.z = static_cast<float>(range * angle.u_z);
      p.velocity = static_cast<float>(nu * lambda_c / 2.0);
      p.snr_db = static_cast<float>((cell.log2_magnitude - cell.noise_log2) * db_per_log2 +
                                    10.0 * std::log10(angle.power_fraction));
      p.bounces = 0;  // until a path explains the cell
      // Power shares of the paths in the windows' main lobes around the cell.
      double best = 0, total = 0, multipath = 0;
      const int first = std::max(0, cell.range_bin - lobe_bins - 1);
      const int last = std::min(num_k, cell.range_bin + lobe_bins);
      for (size_t j = bucket_start[first]; j < bucket_start[last + 1]; ++j) {
        const LabelCandidate& c = by_bin[j];
        const double dk = c.range_bin - cell.range_bin;
        if (std::abs(dk) >= range_lobe) continue;
        const double dd = CyclicDistance(c.doppler_bin, cell.doppler_bin, num_d);
        if (dd >= doppler_lobe) continue;
        const double r = range_tone.Amplitude(dk) / range_peak;
        const double q = doppler_tone.Amplitude(dd) / doppler_peak;
        const double share =
            c.power * r * r * q * q * angles_.ArrayResponse(c.arrival_y, angle.u_y);
        total += share;
        if (c.path->bounces >= 2) multipath += share;
        if (share > best) {
          best = share;
          p.bounces = c.path->bounces;
          p.element = c.path->last_element;
          p.semantic_class = c.path->last_class;
        }
      }
      p.is_ghost = total > 0 && multipath > 0.5 * total;
      frame.points.push_back(p);
      frame.cells.push_back({cell.range_bin, d_signed});
    }
  }
  return frame;
}

SignalChainTiming& SignalChainTiming::operator+=(const SignalChainTiming& o) {
  noise_s += o.noise_s;
  noise_fft_s += o.noise_fft_s;
  paths_s += o.paths_s;
  detection_s += o.detection_s;
  image_s += o.image_s;
  return *this;
}

RadarDetections RadarSignalChain::ProcessFrame(const std::vector<RadarPath>& paths, uint64_t seed,
                                               const LayeredRangeSpectra* layered,
                                               SignalChainTiming* timing) const {
  SignalChainTiming frame_timing;
  auto now = [timing] { return timing != nullptr ? ThreadCpuSeconds() : 0; };
  const double t0 = now();
  const AdcCube noise = NoiseAdc(seed);
  const double t1 = now();
  const RangeDopplerCube cube =
      RangeDopplerCubeOf(paths, noise, layered, timing != nullptr ? &frame_timing : nullptr);
  const double t2 = now();
  RadarDetections frame = ProcessRangeDopplerCube(cube, paths);
  const double t3 = now();
  if (imager_) {
    // Truncated sidelobes 40 dB under the noise of a bin, as the point clouds' (above).
    frame.range_azimuth_image =
        imager_->Image(imager_->FromPaths(paths, noise, 1e-2 * imager_->RangeBinNoise()), 0);
  }
  if (timing != nullptr) {
    frame_timing.noise_s = t1 - t0;
    frame_timing.detection_s = t3 - t2;
    frame_timing.image_s = imager_ ? now() - t3 : 0;
    *timing += frame_timing;
  }
  return frame;
}

std::vector<float> RadarSignalChain::RangeProfile(const std::vector<RadarPath>& paths,
                                                  uint64_t seed) const {
  return range_doppler_.RangeProfile(SynthesizeRangeCube(paths, seed));
}

}  // namespace millimap
