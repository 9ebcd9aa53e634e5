#pragma once
// Synthesis of the complex IF (beat) signal that the ADC of the radar samples in one frame, from
// a list of propagation paths (sim/radar/tracer/radar_path.h), plus thermal noise.
//
// Signal model (FMCW dechirp, TI "Introduction to mmWave sensing"; far-field, narrowband): a path
// of delay tau = length / c, Doppler shift f_D and complex gain g gives, on virtual channel v
// (TX t, RX r, TDM slot s), loop l and ADC sample n,
//   x = A exp(j 2 pi [ (f0 + S t0) tau_v + (S tau - f_D) n / fs - f_D t_chirp ])
//   t0 = adc start time, t_chirp = (l N_tx + s) T_chirp + t0,
//   tau_v = tau - (u_dep . p_t + u_arr . p_r) / c   (the element offsets shorten the path),
//   A = g sqrt(P_tx G(u_dep) G(u_arr) G_rxchain) H(S tau - f_D) e_v
//     (so |A|^2 = P_rx * RX gain * |H|^2, W; G the antenna pattern, antenna_pattern.h, and H the
//     IF filter chain at the path's beat frequency, if_filter.h; e_v the channel's gain and
//     phase error, VirtualChannel::error).
// Dropped: the residual video phase S tau^2 / 2 (a constant phase per path, 0.35 rad at 6 m) and
// the element offsets in the beat frequency (under 0.3 % of a range bin). A positive f_D
// (approaching) turns the phase backwards from chirp to chirp, so the Doppler FFT sees -f_D and the
// radial velocity (positive receding, as TI reports it) is v = nu lambda / 2. Noise: circular
// complex Gaussian per sample with E|n|^2 = k T fs F * G_rxchain, white: the receiver noise is
// referred to the ADC (the data sheet's noise figure is that of the whole chain), so the high-pass
// corners attenuate near returns, not the noise floor.

#include <complex>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/radar/config/antenna_pattern.h"
#include "sim/radar/config/radar_config.h"
#include "sim/radar/synthesis/if_filter.h"
#include "sim/radar/tracer/radar_path.h"

namespace millimap {

// One virtual channel of the TDM-MIMO array: TX `tx` fires in slot `slot` of each loop, RX `rx`.
struct VirtualChannel {
  int tx = 0;
  int rx = 0;
  int slot = 0;
  Eigen::Vector3d position_half_wavelengths{0, 0, 0};  // TX + RX position, half wavelengths
  // Both chains' gain and phase errors (AntennaConfig), a factor on every path's amplitude.
  std::complex<double> error{1, 0};
};
// Virtual channels in cube order: v = slot * NumRx + (index of rx among the enabled RX).
std::vector<VirtualChannel> VirtualChannels(const RadarConfig& config);

// The complex ADC samples of one frame, [virtual channel][loop][sample], row-major, in sqrt(W)
// at the ADC (after the RX gain).
struct AdcCube {
  int channels = 0;
  int chirps = 0;
  int samples = 0;
  std::vector<std::complex<float>> data;

  AdcCube() = default;
  AdcCube(int c, int l, int n) : channels(c), chirps(l), samples(n), data(size_t(c) * l * n) {}
  std::complex<float>& at(int v, int l, int n) {
    return data[(size_t(v) * chirps + l) * samples + n];
  }
  const std::complex<float>& at(int v, int l, int n) const {
    return data[(size_t(v) * chirps + l) * samples + n];
  }
  std::string ToString() const;
};

// Reference synthesis: evaluates the phase of every sample from the formula above, in double.
// Slow (one sine and cosine per path and sample); for tests.
AdcCube SynthesizeDirect(const RadarConfig& config, const std::vector<RadarPath>& paths);

// Fast synthesis of the same signal: the cube factors as C (channel-and-loop phasors, by path)
// times E (sample phasors, by path), both built by phase recurrence, multiplied as one complex
// matrix product.
AdcCube SynthesizeFast(const RadarConfig& config, const std::vector<RadarPath>& paths);

// Per-path factors of the fast synthesis: x[v][l][n] = sum_p channel[p][v * loops + l] *
// exp(j 2 pi sample_cycles[p] n). Shared with the range-domain synthesis
// (range_domain_synthesis.h).
struct PathPhasors {
  int rows = 0;                                 // channels * loops
  std::vector<std::complex<float>> channel;     // [p][row], amplitude and carrier phase
  std::vector<double> sample_cycles;            // [p], beat cycles per ADC sample
};
PathPhasors ComputePathPhasors(const RadarConfig& config, const std::vector<RadarPath>& paths);

// The per-path factors one path at a time, with the config's constants (virtual channels, gains,
// frequencies) worked out once: the fast syntheses call it for every path of every frame.
class PathPhasorModel {
 public:
  static constexpr size_t kMaxChannels = 12;  // 3 TX x 4 RX, the most an AWR1443 has

  explicit PathPhasorModel(const RadarConfig& config);
  int rows() const { return rows_; }  // channels * loops
  const std::vector<VirtualChannel>& channels() const { return channels_; }
  // Writes rows() values to `channel` ([v * loops + l]) and returns sample_cycles.
  double Compute(const RadarPath& path, std::complex<float>* channel) const;
  // The same factored: channel v of loop l is base[v] * loop_step^l. Writes channels().size()
  // values to `base` and returns sample_cycles.
  double ComputeChannels(const RadarPath& path, std::complex<double>* base,
                         std::complex<double>* loop_step) const;
  // ReceivedPower(config, path) (below), W, without its per-call pow.
  double ReceivedPowerW(const RadarPath& path) const;
  // The same after the IF filter chain: ReceivedPowerW |H(S tau - f_D)|^2, W.
  double FilteredPowerW(const RadarPath& path) const;
  // Beat frequency of `path`, Hz: S tau - f_D.
  double BeatHz(const RadarPath& path) const;
  const IfFilterChain& if_filter() const { return if_filter_; }

 private:
  std::vector<VirtualChannel> channels_;
  int loops_ = 0;
  int rows_ = 0;
  // G(u_dep) G(u_arr) / G0^2: the pattern of both ends.
  double Pattern(const RadarPath& path) const;

  AntennaPattern antenna_;
  IfFilterChain if_filter_;
  double power_scale_ = 0;      // P_tx G0^2, W
  double amplitude_scale_ = 0;  // sqrt(P_tx G0^2 G_rxchain)
  double f_adc_ = 0;            // f0 + S t0, Hz
  double t0_ = 0;               // ADC start time, s
  double chirp_time_ = 0;       // s
  double loop_time_ = 0;        // s
  double slope_ = 0;            // S, Hz/s
  double sample_rate_ = 0;      // fs, Hz
  std::vector<Eigen::Vector3d> tx_positions_, rx_positions_;  // of each channel, m
};

// Adds thermal noise drawn from Random(seed, 0): the same seed gives the same bytes.
void AddThermalNoise(const RadarConfig& config, uint64_t seed, AdcCube* cube);

// SynthesizeFast + AddThermalNoise.
AdcCube SynthesizeFrame(const RadarConfig& config, const std::vector<RadarPath>& paths,
                        uint64_t seed);

// Received power of a path before the RX gain and the IF filters, W: P_tx G(u_dep) G(u_arr)
// |gain|^2.
double ReceivedPower(const RadarConfig& config, const RadarPath& path);

}  // namespace millimap
