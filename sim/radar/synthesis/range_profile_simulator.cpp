#include "sim/radar/synthesis/range_profile_simulator.h"

#include <algorithm>
#include <cmath>

#include "sim/core/error.h"
#include "sim/radar/detection/range_doppler.h"
#include "sim/radar/synthesis/if_synthesis.h"

namespace millimap {
namespace {

RadarConfig OneChirpPerChannel(RadarConfig config) {
  config.frame.loops = 1;
  return config;
}

std::vector<ConstructionResponse> ResponsesOf(const EmbreeScene& scene,
                                              const ConstructionLibrary& library,
                                              const std::vector<double>& frequencies) {
  std::vector<ConstructionResponse> out;
  for (const std::string& name : scene.mesh().construction_names) {
    out.emplace_back(library.Require(name, "range profile"), frequencies);
  }
  return out;
}

}  // namespace

bool RangeProfileOptions::IsValid(std::string* error) const {
  if (!tracer.IsValid(error)) {
    if (error != nullptr) *error = "tracer." + *error;
    return false;
  }
  if (!(spectral_table_step_deg > 0 && spectral_table_step_deg <= 10)) {
    if (error != nullptr) *error = "spectral_table_step_deg: expected in (0, 10]";
    return false;
  }
  if (!(spectral_dynamic_range_db >= 0 && exact_spectral_range_db >= 0)) {
    if (error != nullptr)
      *error = "spectral_dynamic_range_db, exact_spectral_range_db: expected >= 0";
    return false;
  }
  if (!std::isfinite(adc_full_scale_dbm)) {
    if (error != nullptr) *error = "adc_full_scale_dbm: expected a number";
    return false;
  }
  if (!(min_path_snr_db <= spectral_min_snr_db)) {
    if (error != nullptr) *error = "min_path_snr_db: expected <= spectral_min_snr_db";
    return false;
  }
  return true;
}

RangeProfileSimulator::RangeProfileSimulator(const EmbreeScene& scene,
                                             const ConstructionLibrary& library,
                                             const RadarConfig& config,
                                             const RangeProfileOptions& options)
    : config_(OneChirpPerChannel(config)),
      phasors_(config_),
      options_(options),
      tracer_(scene, library, config.CenterFrequencyHz(), options.tracer),
      fft_(config.RangeFftSize()),
      window_(HannWindow(config.profile.adc_samples)) {
  std::string error;
  if (!config.IsValid(&error)) ThrowInputError("radar config", error);
  if (!options_.IsValid(&error)) ThrowInputError("range profile", error);
  // f_n = f0 + S (t_adc_start + n / fs): the chirp's frequency when sample n is taken.
  const int samples = config_.profile.adc_samples;
  const double f0 = config_.profile.start_frequency_ghz * 1e9;
  const double t0 = config_.profile.adc_start_time_us * 1e-6;
  frequencies_.resize(samples);
  for (int n = 0; n < samples; ++n) {
    frequencies_[n] = f0 + config_.SlopeHzPerS() * (t0 + n / config_.SampleRateHz());
  }
  responses_ = ResponsesOf(scene, library, frequencies_);
  if (options_.spectral) {
    const double step = options_.spectral_table_step_deg * M_PI / 180;
    table_angles_ = static_cast<int>(std::floor(0.5 * M_PI / step)) + 1;
    std::vector<std::complex<double>> te, tm;
    for (const ConstructionResponse& response : responses_) {
      std::vector<std::complex<float>> table(size_t(table_angles_) * 2 * samples);
      for (int i = 0; i < table_angles_; ++i) {
        response.Reflection(i * step, Polarization::kTE, &te);
        response.Reflection(i * step, Polarization::kTM, &tm);
        std::complex<float>* row = &table[size_t(i) * 2 * samples];
        for (int n = 0; n < samples; ++n) {
          row[n] = std::complex<float>(te[n]);
          row[samples + n] = std::complex<float>(tm[n]);
        }
      }
      tables_.push_back(std::move(table));
    }
  }
  // The Doppler FFT's zero bin at rest (ti_range_profile.h, step 3): the chirp's echo times
  // sum_l w_l, its noise times sqrt(sum_l w_l^2); both times the demo's 2 / N.
  scaling_.adc_full_scale_dbm = options_.adc_full_scale_dbm;
  scaling_.doppler_fft_size = config.DopplerFftSize();
  scaling_.virtual_channels = phasors_.rows();
  if (!scaling_.IsValid(&error)) ThrowInputError("range profile", error);
  double loop_sum = 0, loop_sum_w2 = 0;
  for (float w : HannWindow(config.frame.loops)) {
    loop_sum += w;
    loop_sum_w2 += double(w) * w;
  }
  signal_scale_ = loop_sum / std::sqrt(loop_sum_w2);
  output_scale_ = std::sqrt(loop_sum_w2) * scaling_.DopplerScale() * scaling_.RangeCodesPerSqrtW();
  // Noise per bin: per-sample variance k T fs F G_rx (if_synthesis.h) times sum w^2, against a
  // signal amplified by signal_scale_.
  double sum_w2 = 0;
  for (float w : window_) {
    window_sum_ += w;
    sum_w2 += double(w) * w;
  }
  bin_noise_amplitude_ = std::sqrt(config_.NoisePowerW() *
                                   std::pow(10.0, config_.profile.rx_gain_db / 10.0) * sum_w2) /
                         signal_scale_;
}

bool RangeProfileSimulator::SpectralFactor(const RadarPath& path, bool exact,
                                           std::vector<std::complex<double>>* h,
                                           std::vector<std::complex<double>>* scratch) const {
  const PathReflection& last = path.last_reflection;
  if (!options_.spectral || last.construction < 0 ||
      static_cast<size_t>(last.construction) >= responses_.size()) {
    return false;
  }
  // The tracer applied r(f_c); a coefficient this small carries no usable spectrum shape and
  // its path no power worth a ratio.
  if (std::abs(last.coefficient) < 1e-9) return false;
  if (exact) {
    const ConstructionResponse& response = responses_[last.construction];
    response.Reflection(last.incidence_rad, Polarization::kTE, h);
    response.Reflection(last.incidence_rad, Polarization::kTM, scratch);
  } else {
    const size_t samples = frequencies_.size();
    const double step = options_.spectral_table_step_deg * M_PI / 180;
    const int i = std::clamp(static_cast<int>(std::lround(last.incidence_rad / step)), 0,
                             table_angles_ - 1);
    const std::complex<float>* row = &tables_[last.construction][size_t(i) * 2 * samples];
    h->assign(row, row + samples);
    scratch->assign(row + samples, row + 2 * samples);
  }
  // layered_slab.h works in exp(+j omega t), where a delay dt is exp(-j 2 pi f dt); the beat
  // signal is TX times the conjugate of RX (dechirp), where a delay turns the phase forward
  // (+(f0 + S t0) tau in if_synthesis.h). So R enters the IF as its conjugate:
  // H(f_n) = conj(R(f_n) / r(f_c)), which is 1 at the carrier.
  const std::complex<double> inverse = 1.0 / last.coefficient;
  for (size_t n = 0; n < h->size(); ++n) {
    (*h)[n] = std::conj((last.te_share * (*h)[n] + (1 - last.te_share) * (*scratch)[n]) * inverse);
  }
  return true;
}

std::vector<float> RangeProfileSimulator::ProfileOfPaths(const std::vector<RadarPath>& paths,
                                                         uint64_t seed) const {
  const int num_channels = phasors_.rows();
  const int samples = config_.profile.adc_samples;
  AdcCube adc(num_channels, 1, samples);
  // A_v (loops = 1: one value per channel) and the beat cycles per sample (if_synthesis.h) of
  // every path, and its peak bin amplitude over the channels.
  std::vector<std::complex<float>> phasors(paths.size() * num_channels);
  std::vector<double> cycles(paths.size()), amplitude(paths.size(), 0.0);
  double strongest = 0;
  for (size_t p = 0; p < paths.size(); ++p) {
    std::complex<float>* a = &phasors[p * num_channels];
    cycles[p] = phasors_.Compute(paths[p], a);
    for (int v = 0; v < num_channels; ++v) {
      amplitude[p] = std::max(amplitude[p], double(std::abs(a[v])) * window_sum_);
    }
    strongest = std::max(strongest, amplitude[p]);
  }
  const double spectral_floor =
      std::max(bin_noise_amplitude_ * std::pow(10.0, options_.spectral_min_snr_db / 20),
               strongest * std::pow(10.0, -options_.spectral_dynamic_range_db / 20));
  const double exact_floor = strongest * std::pow(10.0, -options_.exact_spectral_range_db / 20);
  const double path_floor = bin_noise_amplitude_ * std::pow(10.0, options_.min_path_snr_db / 20);
  std::vector<std::complex<double>> h, scratch, tone(samples);
  for (size_t p = 0; p < paths.size(); ++p) {
    if (options_.thermal_noise && amplitude[p] < path_floor) continue;
    // exp(j 2 pi c n) by recurrence in double, times H(f_n) where the path has a spectrum.
    const std::complex<double> step = std::polar(1.0, 2 * M_PI * cycles[p]);
    std::complex<double> z(1, 0);
    for (int n = 0; n < samples; ++n, z *= step) tone[n] = z;
    if (amplitude[p] >= spectral_floor &&
        SpectralFactor(paths[p], amplitude[p] >= exact_floor, &h, &scratch)) {
      for (int n = 0; n < samples; ++n) tone[n] *= h[n];
    }
    for (int v = 0; v < num_channels; ++v) {
      const std::complex<double> a(phasors[p * num_channels + v]);
      std::complex<float>* x = &adc.at(v, 0, 0);
      for (int n = 0; n < samples; ++n) x[n] += std::complex<float>(a * tone[n]);
    }
  }
  for (std::complex<float>& x : adc.data) x *= static_cast<float>(signal_scale_);
  if (options_.thermal_noise) AddThermalNoise(config_, seed, &adc);

  // Windowed, zero-padded range FFT per channel, scaled to the zero-Doppler bin in codes; then
  // TI's log2-magnitude mean over the channels, in dB.
  const int bins = fft_.size();
  std::vector<std::complex<double>> zero_doppler(size_t(num_channels) * bins);
  std::vector<std::complex<float>> line(bins);
  for (int v = 0; v < num_channels; ++v) {
    std::fill(line.begin(), line.end(), std::complex<float>(0, 0));
    const std::complex<float>* x = &adc.at(v, 0, 0);
    for (int n = 0; n < samples; ++n) line[n] = x[n] * window_[n];
    fft_.Forward(line.data());
    for (int k = 0; k < bins; ++k) {
      zero_doppler[size_t(v) * bins + k] = std::complex<double>(line[k]) * output_scale_;
    }
  }
  return TiRangeProfileDb(zero_doppler, num_channels, bins, scaling_);
}

std::vector<float> RangeProfileSimulator::Profile(const Eigen::Isometry3d& world_T_sensor,
                                                  uint64_t seed) const {
  return ProfileOfPaths(tracer_.Trace(world_T_sensor, Eigen::Vector3d::Zero()), seed);
}

}  // namespace millimap
