#pragma once
// The receiver's IF filter chain as a path sees it: a beat tone of frequency f (Hz, S tau - f_D,
// before sampling) leaves the chain scaled by
//   H(f) = H_1(f) H_2(f) D(f),
//   H_i(f) = (j f / f_i) / (1 + j f / f_i)   the two first-order analog high-pass filters, corners
//                                            f_i from profileCfg's hpfCornerFreq1/2 (AWR1443
//                                            data sheet, RF specification, IF bandwidth note),
//   D(f) = 1 on [0, p fs], 10^(-A/20) elsewhere: the digital decimation (anti-alias) filter of
//          complex 1x mode, pass band p fs (p = 0.9, TI SWRA553A 2.1.1) and the data sheet's
//          anti-aliasing attenuation A (> 60 dB) for every frequency that can alias back into
//          the pass band. The shape between the band edge and fs is not published; the frequencies
//          there fold onto the bins above p fs, beyond the sensing range.
// So a reflector beyond the IF band still folds onto a near range bin (modulo fs), but 60 dB down,
// and the near field (f < ~0.5 MHz, R < ~1 m at 70 MHz/us) is attenuated by the high-pass corners.
// Steady-state responses: the filters' transients at the ramp start (time constant
// 1 / (2 pi 175 kHz) = 0.9 us) have settled by the ADC start (7 us in the bundled profile).

#include <complex>

#include "sim/radar/config/radar_config.h"

namespace millimap {

class IfFilterChain {
 public:
  explicit IfFilterChain(const RadarConfig& config);

  // H(f) above, f in Hz.
  std::complex<double> Response(double beat_hz) const;
  // |H(f)|^2.
  double PowerGain(double beat_hz) const { return std::norm(Response(beat_hz)); }
  // |D(f)|: the decimation filter's amplitude alone.
  double DecimationGain(double beat_hz) const;

  double passband_edge_hz() const { return passband_edge_hz_; }  // p fs
  double stopband_gain() const { return stopband_gain_; }        // 10^(-A/20)

 private:
  double hpf1_hz_ = 0, hpf2_hz_ = 0;
  double passband_edge_hz_ = 0;
  double stopband_gain_ = 0;
};

}  // namespace millimap
