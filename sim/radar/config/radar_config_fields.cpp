#include "sim/radar/config/radar_config_fields.h"

namespace millimap {
namespace {

// AWR1443 datasheet: complex ADC output up to 12.5 Msps (IF bandwidth 15 MHz); we reject rates
// above it.
constexpr double kMaxSampleRateKsps = 12500.0;

FieldTable<ChirpProfile> ProfileFields() {
  using P = ChirpProfile;
  return {
      Field("start_frequency_ghz", &P::start_frequency_ghz, Within("[)", 76, 81, "GHz"),
            "startFreq, GHz"),
      Field("idle_time_us", &P::idle_time_us, AtLeast(0), "idleTime before each ramp, us"),
      Field("adc_start_time_us", &P::adc_start_time_us, AtLeast(0),
            "adcStartTime after ramp start, us"),
      Field("ramp_end_time_us", &P::ramp_end_time_us, Above(0), "rampEndTime, us"),
      Field("slope_mhz_per_us", &P::slope_mhz_per_us, Above(0), "freqSlopeConst, MHz/us"),
      Field("adc_samples", &P::adc_samples, Within("[]", 16, 1024),
            "numAdcSamples, complex samples per chirp"),
      Field("sample_rate_ksps", &P::sample_rate_ksps,
            Within("(]", 0, kMaxSampleRateKsps, "ksps (AWR1443 ADC)"), "digOutSampleRate, ksps"),
      Field("rx_gain_db", &P::rx_gain_db, AnyValue(), "rxGain, dB (may be calibrated)"),
      Field("hpf1_corner_khz", &P::hpf1_corner_khz, Above(0, "kHz"),
            "hpfCornerFreq1: first IF high-pass corner, kHz (codes 0-3: 175, 235, 350, 700)"),
      Field("hpf2_corner_khz", &P::hpf2_corner_khz, Above(0, "kHz"),
            "hpfCornerFreq2: second IF high-pass corner, kHz (codes 0-3: 350, 700, 1400, 2800)"),
  };
}

FieldTable<FrameConfig> FrameFields() {
  using F = FrameConfig;
  return {
      // Its indices are checked against the antennas and tx_mask (RadarConfig::IsValid).
      Field("tx_order", &F::tx_order, AnyValue(),
            "TX index (0..2) of each chirp of a loop (chirpCfg txEnableMask), TDM-MIMO"),
      Field("loops", &F::loops, Within("[]", 1, 255),
            "numLoops: chirps per TX per frame (Doppler FFT)"),
      Field("period_ms", &F::period_ms, AnyValue(), "framePeriodicity, ms"),
  };
}

FieldTable<ChannelConfig> ChannelFields() {
  using C = ChannelConfig;
  return {
      Field("rx_mask", &C::rx_mask, Within("[]", 1, 0xF, "(enables 1 to 4 RX, bits 0..3)"),
            "rxChannelEn, bit i = RX i"),
      Field("tx_mask", &C::tx_mask, Within("[]", 1, 0x7, "(enables 1 to 3 TX, bits 0..2)"),
            "txChannelEn, bit i = TX i"),
  };
}

FieldTable<IfChainConfig> IfChainFields() {
  using I = IfChainConfig;
  return {
      Field("passband_fraction", &I::passband_fraction, Within("(]", 0, 1),
            "pass band / complex sample rate (complex 1x: 0.9, TI SWRA553A)"),
      Field("alias_rejection_db", &I::alias_rejection_db, AtLeast(0, "dB"),
            "attenuation of beat frequencies outside it, dB (AWR1443 data sheet: > 60 dB)"),
  };
}

FieldTable<AntennaConfig> AntennaFields() {
  using A = AntennaConfig;
  const auto listed = [](std::vector<double> A::*list) {
    return [list](const A& a) { return !(a.*list).empty(); };
  };
  const char* chain_error = "chain gain / phase errors (uncalibrated board)";
  return {
      // Their board limits and count are checked in RadarConfig::IsValid.
      Field("tx_positions_half_wavelengths", &A::tx_positions_half_wavelengths, AnyValue(),
            "[x, y, z] of TX0..TX2, lambda/2 at startFreq, x forward, y left, z up"),
      Field("rx_positions_half_wavelengths", &A::rx_positions_half_wavelengths, AnyValue(),
            "RX0..RX3, same units"),
      Field("boresight_gain_dbi", &A::boresight_gain_dbi, AnyValue(),
            "G0, realised peak gain of each TX and RX antenna, dBi (AWR1443BOOST: > 9 dBi)"),
      Field("azimuth_half_power_deg", &A::azimuth_half_power_deg, Within("()", 0, 90, "deg"),
            "half the 3 dB beamwidth in azimuth, deg (AWR1443BOOST: +-28)"),
      Field("elevation_half_power_deg", &A::elevation_half_power_deg, Within("()", 0, 90, "deg"),
            "half the 3 dB beamwidth in elevation, deg (AWR1443BOOST: +-14)"),
      Field("board_size_m", &A::board_size_m, AnyValue(),
            "antennas must lie in this square around RX0, m"),
      // Empty for none (written only when given); their counts are checked in IsValid.
      Field("tx_gain_error_db", &A::tx_gain_error_db, Within("[]", -360, 360), chain_error,
            listed(&A::tx_gain_error_db)),
      Field("tx_phase_error_deg", &A::tx_phase_error_deg, Within("[]", -360, 360), chain_error,
            listed(&A::tx_phase_error_deg)),
      Field("rx_gain_error_db", &A::rx_gain_error_db, Within("[]", -360, 360), chain_error,
            listed(&A::rx_gain_error_db)),
      Field("rx_phase_error_deg", &A::rx_phase_error_deg, Within("[]", -360, 360), chain_error,
            listed(&A::rx_phase_error_deg)),
  };
}

FieldTable<LinkBudget> LinkFields() {
  using L = LinkBudget;
  return {
      Field("tx_power_dbm", &L::tx_power_dbm, AnyValue(), "per TX, dBm (AWR1443 datasheet 12 dBm)"),
      Field("noise_figure_db", &L::noise_figure_db, AtLeast(0),
            "receiver noise figure, dB (AWR1443 datasheet 15 dB) (may be calibrated)"),
      Field("temperature_k", &L::temperature_k, Above(0), "noise temperature, K; noise = k T fs F"),
  };
}

FieldTable<ProcessingConfig> ProcessingFields() {
  using P = ProcessingConfig;
  return {
      Field("angle_fft_size", &P::angle_fft_size, PowerOfTwoAtLeast(8),
            "zero-padded azimuth FFT size over the virtual array"),
      Field("multi_peak_fraction", &P::multi_peak_fraction, Within("(]", 0, 1),
            "multiObjBeamForming: further azimuth peaks above this power fraction are points"),
      Field("peak_grouping", &P::peak_grouping, AnyValue(),
            "peakGrouping: keep range-Doppler local maxima only"),
      Field("peak_grouping_range", &P::peak_grouping_range, AnyValue(),
            "peakGrouping rangeDimEn: compare along range"),
      Field("peak_grouping_doppler", &P::peak_grouping_doppler, AnyValue(),
            "peakGrouping dopplerDimEn: compare along Doppler"),
  };
}

FieldTable<RangeAzimuthImageConfig> RangeAzimuthImageFields() {
  using R = RangeAzimuthImageConfig;
  return {
      Field("enabled", &R::enabled, AnyValue(), ""),
      // Checked against frame.tx_order and frame.loops in RadarConfig::IsValid.
      Field("azimuth_tx", &R::azimuth_tx, AnyValue(), "TX of the azimuth array"),
      Field("loop", &R::loop, AnyValue(), "loop whose chirps are used"),
      Field("magnitude_threshold", &R::magnitude_threshold, Within("()", 0, 1),
            "cells at or above this share of the largest"),
      Field("skipped_bins", &R::skipped_bins, AnyValue(), "first range bins left out"),
  };
}

}  // namespace

const FieldTable<CfarConfig>& CfarConfigFields() {
  using C = CfarConfig;
  static const FieldTable<CfarConfig> table = {
      Field("enabled", &C::enabled, AnyValue(), "run this CFAR pass"),
      WordField<C>("mode",
                   {[](const C& c) { return std::string(ToString(c.mode)); },
                    [](const std::string& word, C* c) { return ParseCfarMode(word, &c->mode); },
                    "CFAR mode", "CA, CAGO, CASO or OS"},
                   "averageMode: CA (0), CAGO (1), CASO (2); OS = ordered statistic (not in TI's "
                   "SDK)"),
      Field("window", &C::window, AtLeast(1, "cell"), "winLen: noise cells on each side"),
      Field("guard", &C::guard, AtLeast(0), "guardLen: guard cells on each side"),
      Field("noise_divide_shift", &C::noise_divide_shift, Within("[]", 0, 16),
            "noiseDivShift: noise = window sum >> shift (CA: log2(2 window), GO/SO: "
            "log2(window))"),
      Field("cyclic", &C::cyclic, AnyValue(), "cyclicMode: wrap at the ends"),
      Field("threshold_ti", &C::threshold_ti, AnyValue(),
            "thresholdScale, log2 magnitude in Q9: dB = value * 6.02 / 512 (may be calibrated)"),
      // Checked against the window, for OS only, in RadarConfig::IsValid.
      Field("os_rank", &C::os_rank, AnyValue(),
            "OS only: rank of the noise cell used, 1 .. 2 window"),
  };
  return table;
}

const FieldTable<RadarConfig>& RadarConfigFields() {
  using R = RadarConfig;
  static const FieldTable<RadarConfig> table = {
      Field("sensor", &R::sensor, AnyValue(), "the radar's name in the Recordings"),
      Section("profile", &R::profile, ProfileFields(), "profileCfg"),
      Section("frame", &R::frame, FrameFields(), "frameCfg and chirpCfg"),
      Section("channels", &R::channels, ChannelFields(), "channelCfg"),
      Section("if_chain", &R::if_chain, IfChainFields(),
              "not in a .cfg: the receiver's decimation filter"),
      Section("cfar_range", &R::cfar_range, CfarConfigFields(),
              "cfarCfg procDirection 0 (along range)"),
      Section("cfar_doppler", &R::cfar_doppler, CfarConfigFields(),
              "cfarCfg procDirection 1 (along Doppler)"),
      Section("antenna", &R::antenna, AntennaFields(),
              "not in a .cfg: the board (AWR1443BOOST layout by default)"),
      Section("link", &R::link, LinkFields(), "link budget"),
      Section("processing", &R::processing, ProcessingFields(), "beyond cfarCfg"),
      Field("sensing_radius_m", &R::sensing_radius_m, Above(0),
            "points beyond are dropped (milliMap: mostly multipath), m"),
      // Written, and its rules checked, only when enabled.
      Section("range_azimuth_image", &R::range_azimuth_image, RangeAzimuthImageFields(),
              "RadarHD's image of each frame (range_azimuth_image.h)",
              [](const R& r) { return r.range_azimuth_image.enabled; }),
  };
  return table;
}

}  // namespace millimap
