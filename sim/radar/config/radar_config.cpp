#include "sim/radar/config/radar_config.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <tuple>

#include "sim/core/error.h"
#include "sim/radar/config/antenna_pattern.h"
#include "sim/radar/config/radar_config_fields.h"

namespace millimap {
namespace {

int NextPowerOfTwo(int n) {
  int p = 1;
  while (p < n) p <<= 1;
  return p;
}

bool Fail(std::string* error, const std::string& key, const std::string& what) {
  if (error != nullptr) *error = key + ": " + what;
  return false;
}

// The rules of each key are in CfarConfigFields(); the mode's range and os_rank against the
// window remain.
bool CheckCfar(const CfarConfig& c, const std::string& key, std::string* error) {
  const int mode = static_cast<int>(c.mode);
  if (mode < 0 || mode > 3) return Fail(error, key + ".mode", "unknown CFAR mode");
  if (c.mode == CfarMode::kOs && (c.os_rank < 1 || c.os_rank > 2 * c.window)) {
    return Fail(error, key + ".os_rank", "must be in [1, 2 * window]");
  }
  return true;
}

}  // namespace

const char* ToString(CfarMode mode) {
  switch (mode) {
    case CfarMode::kCa:
      return "CA";
    case CfarMode::kCago:
      return "CAGO";
    case CfarMode::kCaso:
      return "CASO";
    case CfarMode::kOs:
      return "OS";
  }
  return "unknown";
}

bool ParseCfarMode(const std::string& name, CfarMode* mode) {
  std::string upper = name;
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  for (CfarMode m : {CfarMode::kCa, CfarMode::kCago, CfarMode::kCaso, CfarMode::kOs}) {
    if (upper == ToString(m)) {
      *mode = m;
      return true;
    }
  }
  return false;
}

// 20 log10(2) dB per log2 unit of magnitude, 512 TI units per log2 unit (Q9).
double CfarConfig::ThresholdDb() const { return threshold_ti / 512.0 * 20.0 * std::log10(2.0); }

double RadarConfig::Wavelength() const {
  return kSpeedOfLight / (profile.start_frequency_ghz * 1e9);
}
double RadarConfig::SlopeHzPerS() const { return profile.slope_mhz_per_us * 1e12; }
double RadarConfig::SampleRateHz() const { return profile.sample_rate_ksps * 1e3; }
double RadarConfig::AdcTime() const { return profile.adc_samples / SampleRateHz(); }
double RadarConfig::ChirpTime() const {
  return (profile.idle_time_us + profile.ramp_end_time_us) * 1e-6;
}
double RadarConfig::AdcBandwidthHz() const { return SlopeHzPerS() * AdcTime(); }
double RadarConfig::CenterFrequencyHz() const {
  return profile.start_frequency_ghz * 1e9 +
         SlopeHzPerS() * (profile.adc_start_time_us * 1e-6 + 0.5 * AdcTime());
}
int RadarConfig::NumRx() const { return static_cast<int>(RxIndices().size()); }
int RadarConfig::RangeFftSize() const { return NextPowerOfTwo(profile.adc_samples); }
int RadarConfig::DopplerFftSize() const { return NextPowerOfTwo(frame.loops); }

// Range resolution: two beat tones are resolved when they differ by 1 / T_adc, i.e.
// dR = c / (2 S T_adc) = c / (2 B_adc) (TI, "Introduction to mmWave sensing").
double RadarConfig::RangeResolution() const { return kSpeedOfLight / (2.0 * AdcBandwidthHz()); }
// One range-FFT bin is fs / N_fft in beat frequency; R = f c / (2 S).
double RadarConfig::RangeBinSize() const {
  return SampleRateHz() * kSpeedOfLight / (2.0 * SlopeHzPerS() * RangeFftSize());
}
// The IF chain passes about 80 % of the complex sample rate (TI mmWave visualizer:
// max range = 0.8 * range resolution * ADC samples = 0.8 fs c / (2 S)).
double RadarConfig::MaxRange() const {
  return 0.8 * SampleRateHz() * kSpeedOfLight / (2.0 * SlopeHzPerS());
}
// Same-TX chirps repeat every N_tx T_chirp; the phase step 4 pi v T / lambda must stay in
// (-pi, pi]: v_max = lambda / (4 N_tx T_chirp).
double RadarConfig::MaxVelocity() const { return Wavelength() / (4.0 * NumTx() * ChirpTime()); }
double RadarConfig::VelocityResolution() const { return 2.0 * MaxVelocity() / frame.loops; }
// Thermal noise of a complex sample: k T B F with B = fs (complex baseband).
double RadarConfig::NoisePowerW() const {
  return kBoltzmann * link.temperature_k * SampleRateHz() *
         std::pow(10.0, link.noise_figure_db / 10.0);
}
double RadarConfig::TxPowerW() const { return 1e-3 * std::pow(10.0, link.tx_power_dbm / 10.0); }

std::vector<int> RadarConfig::RxIndices() const {
  std::vector<int> rx;
  for (int i = 0; i < static_cast<int>(antenna.rx_positions_half_wavelengths.size()); ++i) {
    if (channels.rx_mask & (1 << i)) rx.push_back(i);
  }
  return rx;
}

Eigen::Vector3d RadarConfig::TxPosition(int tx) const {
  return antenna.tx_positions_half_wavelengths[tx] * (0.5 * Wavelength());
}
Eigen::Vector3d RadarConfig::RxPosition(int rx) const {
  return antenna.rx_positions_half_wavelengths[rx] * (0.5 * Wavelength());
}

double RadarConfig::ElementGain(const Eigen::Vector3d& u) const {
  return AntennaPattern(antenna).Gain(u);
}

// The rules of each key are in the field table (radar_config_fields.cpp); what follows checks
// keys against each other.
bool RadarConfig::IsValid(std::string* error) const {
  if (!CheckFields(RadarConfigFields(), *this, error)) return false;
  const ChirpProfile& p = profile;
  const double adc_end_us = p.adc_start_time_us + p.adc_samples / (p.sample_rate_ksps * 1e-3);
  if (adc_end_us > p.ramp_end_time_us) {
    std::ostringstream s;
    s << "the ADC window ends at " << adc_end_us << " us (adc_start_time_us + adc_samples / "
      << "sample_rate), after the ramp end " << p.ramp_end_time_us << " us";
    return Fail(error, "profile.adc_samples", s.str());
  }
  if (p.start_frequency_ghz * 1e9 + SlopeHzPerS() * p.ramp_end_time_us * 1e-6 > 81e9 + 1) {
    return Fail(error, "profile.slope_mhz_per_us", "the ramp leaves the 76-81 GHz band");
  }
  if (frame.tx_order.empty() || frame.tx_order.size() > 3) {
    return Fail(error, "frame.tx_order", "must list 1 to 3 TX indices");
  }
  for (int tx : frame.tx_order) {
    if (tx < 0 || tx >= static_cast<int>(antenna.tx_positions_half_wavelengths.size())) {
      return Fail(error, "frame.tx_order", "TX index " + std::to_string(tx) + " has no antenna");
    }
    if (!(channels.tx_mask & (1 << tx))) {
      return Fail(error, "frame.tx_order", "TX " + std::to_string(tx) + " is off in tx_mask");
    }
  }
  if (frame.period_ms * 1e-3 < frame.loops * NumTx() * ChirpTime()) {
    return Fail(error, "frame.period_ms", "shorter than the chirps of one frame");
  }
  if (!CheckCfar(cfar_range, "cfar_range", error)) return false;
  if (!CheckCfar(cfar_doppler, "cfar_doppler", error)) return false;
  const double half_board = 0.5 * antenna.board_size_m / (0.5 * Wavelength());
  for (const auto& [key, list] :
       {std::pair<const char*, const std::vector<Eigen::Vector3d>*>{
            "antenna.tx_positions_half_wavelengths", &antenna.tx_positions_half_wavelengths},
        {"antenna.rx_positions_half_wavelengths", &antenna.rx_positions_half_wavelengths}}) {
    for (size_t i = 0; i < list->size(); ++i) {
      if ((*list)[i].cwiseAbs().maxCoeff() > half_board) {
        return Fail(error, key + ("[" + std::to_string(i) + "]"),
                    "outside the board (antenna.board_size_m square around RX0)");
      }
    }
  }
  if (antenna.rx_positions_half_wavelengths.size() != 4) {
    return Fail(error, "antenna.rx_positions_half_wavelengths", "must list 4 RX antennas");
  }
  for (const auto& [key, list, count] :
       {std::tuple<const char*, const std::vector<double>*, size_t>{
            "antenna.tx_gain_error_db", &antenna.tx_gain_error_db, 3},
        {"antenna.tx_phase_error_deg", &antenna.tx_phase_error_deg, 3},
        {"antenna.rx_gain_error_db", &antenna.rx_gain_error_db, 4},
        {"antenna.rx_phase_error_deg", &antenna.rx_phase_error_deg, 4}}) {
    if (!list->empty() && list->size() != count) {
      return Fail(error, key, "must list " + std::to_string(count) + " values, or none");
    }
  }
  const RangeAzimuthImageConfig& image = range_azimuth_image;
  if (image.enabled) {
    if (image.azimuth_tx.empty()) {
      return Fail(error, "range_azimuth_image.azimuth_tx", "must list at least one TX");
    }
    for (int tx : image.azimuth_tx) {
      if (std::find(frame.tx_order.begin(), frame.tx_order.end(), tx) == frame.tx_order.end()) {
        return Fail(error, "range_azimuth_image.azimuth_tx",
                    "TX " + std::to_string(tx) + " fires in no chirp of frame.tx_order");
      }
    }
    if (image.loop < 0 || image.loop >= frame.loops) {
      return Fail(error, "range_azimuth_image.loop", "must be in [0, frame.loops)");
    }
    if (image.skipped_bins < 0 || image.skipped_bins >= RangeFftSize()) {
      return Fail(error, "range_azimuth_image.skipped_bins", "must be in [0, range FFT size)");
    }
  }
  return true;
}

const RadarConfig& RequireValid(const RadarConfig& config) {
  std::string error;
  if (!config.IsValid(&error)) ThrowInputError("RadarConfig", error);
  return config;
}

std::string RadarConfig::ToString() const {
  std::ostringstream s;
  s << "RadarConfig{" << profile.start_frequency_ghz << " GHz, slope " << profile.slope_mhz_per_us
    << " MHz/us, " << profile.adc_samples << " samples at " << profile.sample_rate_ksps << " ksps, "
    << NumTx() << " TX x " << NumRx() << " RX, " << frame.loops << " loops; range resolution "
    << RangeResolution() << " m, bin " << RangeBinSize() << " m, max range " << MaxRange()
    << " m, max velocity " << MaxVelocity() << " m/s, velocity resolution " << VelocityResolution()
    << " m/s, CFAR " << millimap::ToString(cfar_range.mode) << " " << cfar_range.ThresholdDb()
    << " dB}";
  return s.str();
}

}  // namespace millimap
