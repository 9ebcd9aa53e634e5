#pragma once
// The range profile TI's mmWave SDK demo for the xWR14xx sends (MMWDEMO_OUTPUT_MSG_RANGE_PROFILE,
// SDK 1.x, AWR1443): the zero-Doppler column of the detection matrix, from a frame's complex
// range-FFT outputs per virtual channel, in TI's fixed-point scaling; the Recording stores it in
// dB. The same quantity for simulated and imported profiles (sim/recording/README.md).
//
// The demo's chain on the hardware accelerator (xwr14xx mmw demo, config_hwa_util.c):
//   1. ADC: complex 16-bit samples; a full-scale tone has amplitude 2^15 codes. The power at the
//      ADC (after the RX gain) of a full-scale tone is `adc_full_scale_dbm`.
//   2. Range FFT: window, FFT with butterfly scaling 0x3 (1/2 in 2 stages): X1 = (1/4) FFT(w x).
//   3. Doppler FFT over the loops: Hann window, butterfly scaling (N - 1) >> 1, i.e. 1/2 in all
//      but one of the log2 N stages: X2 = (2/N) sum_l w_l X1_l. For a radar at rest (a survey
//      dwell) every loop holds the same echo, so the zero-Doppler bin is (2/N) (sum_l w_l) X1
//      plus noise whose variance is (2/N)^2 (sum_l w_l^2) times one chirp's.
//   4. log2 |X2| per virtual channel (the HWA's log2-magnitude, clipped at 0 for |X2| < 1 code).
//   5. The "sum of log2 magnitudes of received antennas" is an FFT of size M = 2^ceil(log2 V)
//      over the V channels' log2 values with 1/2 scaling in every stage: its DC bin is
//      (1/M) sum_v log2 |X2_v| (for the AWR1443's 8 virtual channels the channels' mean; this
//      is also why cfarCfg thresholds read as log2 magnitude of one channel, 768 = 1.5 = 9 dB).
//   6. Q9: round(512 x that); the Recording's dB = 20 log10(2) Q9 / 512 = 6.0206 Q9 / 512.
// Not modelled: the 16-bit saturation of the FFT outputs (a strong echo at 0.5 m can come
// within a few dB of it) and the IF high-pass filters.

#include <complex>
#include <string>
#include <vector>

namespace millimap {

struct TiRangeProfileScaling {
  // dBm at the ADC (after the RX gain) of a full-scale complex tone: TI quotes the AWR/IWR1443
  // in-band input 1-dB compression as -23, -35, -47 dBm at 24, 36, 48 dB RX gain (TI E2E forum,
  // "IWR1443: IWR1443 RF questions", 2018), i.e. +1 dBm at the ADC whatever the gain; assumed
  // to be the full scale.
  double adc_full_scale_dbm = 1.0;
  int range_scaled_stages = 2;  // butterflyScaling 0x3 of the demo's range FFT
  int doppler_fft_size = 16;    // N of the Doppler FFT (the frame's loops, a power of two)
  int virtual_channels = 8;     // V

  bool IsValid(std::string* error) const;
  // Factor from the range FFT of samples in sqrt(W) at the ADC to X1 in codes.
  double RangeCodesPerSqrtW() const;
  // Factor 2 / N of the Doppler FFT's scaling.
  double DopplerScale() const;
  // M of step 5.
  int SumFftSize() const;
};

// Q9 steps per dB: 512 / (20 log10 2).
constexpr double kTiQ9PerDb = 512.0 / 6.020599913279624;

// The profile in dB (steps 4 to 6) from X2_v[k] in codes, [channel][bin] row-major.
std::vector<float> TiRangeProfileDb(const std::vector<std::complex<double>>& zero_doppler,
                                    int channels, int bins, const TiRangeProfileScaling& scaling);

}  // namespace millimap
