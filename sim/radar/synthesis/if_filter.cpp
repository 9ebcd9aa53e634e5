#include "sim/radar/synthesis/if_filter.h"

#include <cmath>

namespace millimap {
namespace {

// First-order high-pass (j x) / (1 + j x), x = f / f_c.
std::complex<double> HighPass(double f, double corner) {
  const std::complex<double> jx(0, f / corner);
  return jx / (1.0 + jx);
}

}  // namespace

IfFilterChain::IfFilterChain(const RadarConfig& config)
    : hpf1_hz_(config.profile.hpf1_corner_khz * 1e3),
      hpf2_hz_(config.profile.hpf2_corner_khz * 1e3),
      passband_edge_hz_(config.if_chain.passband_fraction * config.SampleRateHz()),
      stopband_gain_(std::pow(10.0, -config.if_chain.alias_rejection_db / 20.0)) {}

double IfFilterChain::DecimationGain(double beat_hz) const {
  return beat_hz >= 0 && beat_hz <= passband_edge_hz_ ? 1.0 : stopband_gain_;
}

std::complex<double> IfFilterChain::Response(double beat_hz) const {
  return HighPass(beat_hz, hpf1_hz_) * HighPass(beat_hz, hpf2_hz_) * DecimationGain(beat_hz);
}

}  // namespace millimap
