#include "sim/radar/synthesis/if_synthesis.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/core/error.h"
#include "sim/core/random.h"

namespace millimap {
namespace {

using Complexd = std::complex<double>;

// Per-path quantities shared by both syntheses.
struct PathTerms {
  Complexd amplitude;        // A, sqrt(W) at the ADC
  double tau = 0;            // s
  double sample_cycles = 0;  // (S tau - f_D) / fs: cycles per sample
};

PathTerms TermsOf(const RadarConfig& config, const RadarPath& path) {
  PathTerms t;
  const double rx_chain = std::pow(10.0, config.profile.rx_gain_db / 10.0);
  t.tau = path.length_m / kSpeedOfLight;
  const double beat_hz = config.SlopeHzPerS() * t.tau - path.doppler_hz;
  t.amplitude = path.gain *
                std::sqrt(config.TxPowerW() * config.ElementGain(path.departure) *
                          config.ElementGain(path.arrival) * rx_chain) *
                IfFilterChain(config).Response(beat_hz);
  t.sample_cycles = beat_hz / config.SampleRateHz();
  return t;
}

// Phase (cycles) of sample 0 of loop 0 on virtual channel `vc`.
double ChannelCycles(const RadarConfig& config, const RadarPath& path, const PathTerms& t,
                     const VirtualChannel& vc) {
  const double t0 = config.profile.adc_start_time_us * 1e-6;
  const double f_adc = config.profile.start_frequency_ghz * 1e9 + config.SlopeHzPerS() * t0;
  const double offset =
      path.departure.dot(config.TxPosition(vc.tx)) + path.arrival.dot(config.RxPosition(vc.rx));
  const double tau_v = t.tau - offset / kSpeedOfLight;
  const double t_chirp = vc.slot * config.ChirpTime() + t0;
  return f_adc * tau_v - path.doppler_hz * t_chirp;
}

Complexd Phasor(double cycles) {
  const double angle = 2.0 * M_PI * (cycles - std::floor(cycles));
  return {std::cos(angle), std::sin(angle)};
}

}  // namespace

std::vector<VirtualChannel> VirtualChannels(const RadarConfig& config) {
  std::vector<VirtualChannel> channels;
  const std::vector<int> rx = config.RxIndices();
  const AntennaConfig& a = config.antenna;
  auto value = [](const std::vector<double>& list, int i) {
    return i < static_cast<int>(list.size()) ? list[i] : 0.0;
  };
  for (int slot = 0; slot < config.NumTx(); ++slot) {
    for (int r : rx) {
      VirtualChannel vc;
      vc.tx = config.frame.tx_order[slot];
      vc.rx = r;
      vc.slot = slot;
      vc.position_half_wavelengths = config.antenna.tx_positions_half_wavelengths[vc.tx] +
                                     config.antenna.rx_positions_half_wavelengths[r];
      const double gain_db = value(a.tx_gain_error_db, vc.tx) + value(a.rx_gain_error_db, r);
      const double phase_deg = value(a.tx_phase_error_deg, vc.tx) + value(a.rx_phase_error_deg, r);
      vc.error = std::polar(std::pow(10.0, gain_db / 20.0), phase_deg * M_PI / 180.0);
      channels.push_back(vc);
    }
  }
  return channels;
}

std::string AdcCube::ToString() const {
  std::ostringstream s;
  s << "AdcCube{" << channels << " channels x " << chirps << " chirps x " << samples << " samples}";
  return s.str();
}

double ReceivedPower(const RadarConfig& config, const RadarPath& path) {
  const AntennaPattern antenna(config.antenna);
  return config.TxPowerW() * antenna.Gain(path.departure) * antenna.Gain(path.arrival) *
         std::norm(path.gain);
}

AdcCube SynthesizeDirect(const RadarConfig& config, const std::vector<RadarPath>& paths) {
  const std::vector<VirtualChannel> vcs = VirtualChannels(config);
  const int loops = config.frame.loops;
  const int samples = config.profile.adc_samples;
  const double loop_time = config.NumTx() * config.ChirpTime();
  AdcCube cube(static_cast<int>(vcs.size()), loops, samples);
  std::vector<Complexd> sum(cube.data.size(), Complexd(0, 0));
  for (const RadarPath& path : paths) {
    const PathTerms t = TermsOf(config, path);
    for (size_t v = 0; v < vcs.size(); ++v) {
      const double base = ChannelCycles(config, path, t, vcs[v]);
      for (int l = 0; l < loops; ++l) {
        const double loop_cycles = base - path.doppler_hz * l * loop_time;
        for (int n = 0; n < samples; ++n) {
          sum[(v * loops + l) * samples + n] +=
              t.amplitude * vcs[v].error * Phasor(loop_cycles + t.sample_cycles * n);
        }
      }
    }
  }
  for (size_t i = 0; i < sum.size(); ++i) cube.data[i] = std::complex<float>(sum[i]);
  return cube;
}

PathPhasorModel::PathPhasorModel(const RadarConfig& config)
    : channels_(VirtualChannels(config)),
      loops_(config.frame.loops),
      rows_(static_cast<int>(channels_.size()) * config.frame.loops),
      antenna_(config.antenna),
      if_filter_(config),
      t0_(config.profile.adc_start_time_us * 1e-6),
      chirp_time_(config.ChirpTime()),
      loop_time_(config.NumTx() * config.ChirpTime()),
      slope_(config.SlopeHzPerS()),
      sample_rate_(config.SampleRateHz()) {
  const double g0 = antenna_.peak_gain();
  const double rx_chain = std::pow(10.0, config.profile.rx_gain_db / 10.0);
  power_scale_ = config.TxPowerW() * g0 * g0;
  amplitude_scale_ = std::sqrt(power_scale_ * rx_chain);
  f_adc_ = config.profile.start_frequency_ghz * 1e9 + slope_ * t0_;
  if (channels_.size() > kMaxChannels) {
    ThrowInputError("antenna", "at most 12 virtual channels are supported");
  }
  for (const VirtualChannel& vc : channels_) {
    tx_positions_.push_back(config.TxPosition(vc.tx));
    rx_positions_.push_back(config.RxPosition(vc.rx));
  }
}

double PathPhasorModel::Pattern(const RadarPath& path) const {
  return antenna_.ShapeProduct(path.departure, path.arrival);
}

double PathPhasorModel::ReceivedPowerW(const RadarPath& path) const {
  return power_scale_ * Pattern(path) * std::norm(path.gain);
}

double PathPhasorModel::BeatHz(const RadarPath& path) const {
  return slope_ * path.length_m / kSpeedOfLight - path.doppler_hz;
}

double PathPhasorModel::FilteredPowerW(const RadarPath& path) const {
  return ReceivedPowerW(path) * if_filter_.PowerGain(BeatHz(path));
}

double PathPhasorModel::ComputeChannels(const RadarPath& path, Complexd* base,
                                        Complexd* loop_step) const {
  // The terms of TermsOf and ChannelCycles above, with the constants hoisted.
  const double tau = path.length_m / kSpeedOfLight;
  const double beat_hz = slope_ * tau - path.doppler_hz;
  const Complexd amplitude =
      path.gain * (amplitude_scale_ * std::sqrt(Pattern(path))) * if_filter_.Response(beat_hz);
  const int num_channels = static_cast<int>(channels_.size());
  for (int v = 0; v < num_channels; ++v) {
    const double offset = path.departure.dot(tx_positions_[v]) + path.arrival.dot(rx_positions_[v]);
    const double t_chirp = channels_[v].slot * chirp_time_ + t0_;
    // The phase reduced to one cycle in double, then its sine and cosine in float: the values
    // are stored as floats anyway.
    const double cycles = f_adc_ * (tau - offset / kSpeedOfLight) - path.doppler_hz * t_chirp;
    float sine, cosine;
    sincosf(static_cast<float>(2.0 * M_PI * (cycles - std::floor(cycles))), &sine, &cosine);
    base[v] = amplitude * channels_[v].error * Complexd(cosine, sine);
  }
  *loop_step = Phasor(-path.doppler_hz * loop_time_);
  return beat_hz / sample_rate_;
}

double PathPhasorModel::Compute(const RadarPath& path, std::complex<float>* row) const {
  Complexd base[kMaxChannels], loop_step;
  const double sample_cycles = ComputeChannels(path, base, &loop_step);
  // Loop to loop by recurrence in double (the phase error after 255 steps is ~1e-13 rad), all
  // channels side by side so the products do not wait on each other; written out, since
  // std::complex products check for NaN at every step.
  double re[kMaxChannels], im[kMaxChannels];
  const int num_channels = static_cast<int>(channels_.size());
  for (int v = 0; v < num_channels; ++v) {
    re[v] = base[v].real();
    im[v] = base[v].imag();
  }
  const double step_re = loop_step.real(), step_im = loop_step.imag();
  for (int l = 0; l < loops_; ++l) {
    for (int v = 0; v < num_channels; ++v) {
      row[v * loops_ + l] =
          std::complex<float>(static_cast<float>(re[v]), static_cast<float>(im[v]));
      const double next_re = re[v] * step_re - im[v] * step_im;
      im[v] = re[v] * step_im + im[v] * step_re;
      re[v] = next_re;
    }
  }
  return sample_cycles;
}

PathPhasors ComputePathPhasors(const RadarConfig& config, const std::vector<RadarPath>& paths) {
  const PathPhasorModel model(config);
  PathPhasors out;
  out.rows = model.rows();
  out.channel.resize(paths.size() * out.rows);
  out.sample_cycles.resize(paths.size());
  for (size_t p = 0; p < paths.size(); ++p) {
    out.sample_cycles[p] = model.Compute(paths[p], &out.channel[p * out.rows]);
  }
  return out;
}

AdcCube SynthesizeFast(const RadarConfig& config, const std::vector<RadarPath>& paths) {
  using MatrixC =
      Eigen::Matrix<std::complex<float>, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using ColMatrixC = Eigen::Matrix<std::complex<float>, Eigen::Dynamic, Eigen::Dynamic>;
  const int samples = config.profile.adc_samples;
  const int num_paths = static_cast<int>(paths.size());
  AdcCube cube(config.NumVirtual(), config.frame.loops, samples);
  if (num_paths == 0) return cube;
  const PathPhasors phasors = ComputePathPhasors(config, paths);
  // C[row][p] (stored path by path, i.e. column-major) times E[p][n], the beat tones.
  const Eigen::Map<const ColMatrixC> c(phasors.channel.data(), phasors.rows, num_paths);
  MatrixC e(num_paths, samples);
  for (int p = 0; p < num_paths; ++p) {
    const Complexd step = Phasor(phasors.sample_cycles[p]);
    Complexd value(1, 0);
    for (int n = 0; n < samples; ++n) {
      e(p, n) = std::complex<float>(value);
      value *= step;
    }
  }
  Eigen::Map<MatrixC> out(cube.data.data(), phasors.rows, samples);
  out.noalias() = c * e;
  return cube;
}

void AddThermalNoise(const RadarConfig& config, uint64_t seed, AdcCube* cube) {
  const double rx_chain = std::pow(10.0, config.profile.rx_gain_db / 10.0);
  // Each of the real and imaginary parts carries half the power.
  const double sigma = std::sqrt(0.5 * config.NoisePowerW() * rx_chain);
  // Marsaglia's polar method (1964): a pair of independent normals from a point drawn uniformly
  // in the unit disc, with one log and one square root and no trigonometry. In blocks: first the
  // accepted points in the order the draws give them, then their scales, which do not wait on
  // each other (or on the generator), so their logs overlap.
  constexpr size_t kBlock = 256;
  double u[kBlock], v[kBlock], s[kBlock];
  Random random(seed, 0);
  std::complex<float>* x = cube->data.data();
  for (size_t done = 0, total = cube->data.size(); done < total;) {
    const size_t count = std::min(kBlock, total - done);
    for (size_t i = 0; i < count;) {
      u[i] = 2.0 * random.Uniform() - 1.0;
      v[i] = 2.0 * random.Uniform() - 1.0;
      s[i] = u[i] * u[i] + v[i] * v[i];
      i += s[i] < 1.0 && s[i] != 0.0;  // a point off the disc (or at its centre) is drawn again
    }
    for (size_t i = 0; i < count; ++i) {
      const double scale = sigma * std::sqrt(-2.0 * std::log(s[i]) / s[i]);
      x[done + i] +=
          std::complex<float>(static_cast<float>(u[i] * scale), static_cast<float>(v[i] * scale));
    }
    done += count;
  }
}

AdcCube SynthesizeFrame(const RadarConfig& config, const std::vector<RadarPath>& paths,
                        uint64_t seed) {
  AdcCube cube = SynthesizeFast(config, paths);
  AddThermalNoise(config, seed, &cube);
  return cube;
}

}  // namespace millimap
