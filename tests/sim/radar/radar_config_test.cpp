#include "sim/radar/config/radar_config.h"

#include <gtest/gtest.h>

namespace millimap {
namespace {

std::string ErrorOf(const RadarConfig& config) {
  std::string error;
  EXPECT_FALSE(config.IsValid(&error));
  return error;
}

TEST(RadarConfig, DefaultsDeriveTheFactsFigures) {
  const RadarConfig c;
  std::string error;
  ASSERT_TRUE(c.IsValid(&error)) << error;
  // T_adc = 240 / 4.884 MHz = 49.14 us; B = 70 MHz/us * 49.14 us = 3.440 GHz; c / 2B = 0.04357 m.
  EXPECT_NEAR(c.RangeResolution(), 0.04357, 1e-4);
  // fs c / (2 S 256) = 4.884e6 * 2.998e8 / (1.4e14 * 256) = 0.04086 m per bin.
  EXPECT_NEAR(c.RangeBinSize(), 0.04086, 1e-4);
  EXPECT_EQ(c.RangeFftSize(), 256);
  // lambda(77 GHz) / (4 * 2 * 96.14 us) = 5.062 m/s; resolution 2 v / 16 = 0.633 m/s.
  EXPECT_NEAR(c.MaxVelocity(), 5.062, 1e-3);
  EXPECT_NEAR(c.VelocityResolution(), 0.633, 1e-3);
  EXPECT_NEAR(c.MaxRange(), 0.8 * 10.46, 0.01);
  EXPECT_EQ(c.NumVirtual(), 8);
}

TEST(RadarConfig, InvalidSettingsNameTheKey) {
  RadarConfig c;
  c.profile.adc_samples = 256;  // 7 us + 256 / 4.884 MHz = 59.4 us > 57.14 us ramp
  EXPECT_EQ(ErrorOf(c).rfind("profile.adc_samples: the ADC window ends at", 0), 0u) << ErrorOf(c);
  c = RadarConfig();
  c.profile.sample_rate_ksps = 20000;
  EXPECT_EQ(ErrorOf(c).rfind("profile.sample_rate_ksps:", 0), 0u);
  c = RadarConfig();
  c.cfar_range.mode = static_cast<CfarMode>(7);
  EXPECT_EQ(ErrorOf(c), "cfar_range.mode: unknown CFAR mode");
  c = RadarConfig();
  c.antenna.tx_positions_half_wavelengths[1] = {0, -40, 1};  // 15.6 cm off RX0
  EXPECT_EQ(ErrorOf(c).rfind("antenna.tx_positions_half_wavelengths[1]:", 0), 0u);
  c = RadarConfig();
  c.frame.tx_order = {0, 1};  // TX1 is off in tx_mask 0b101
  EXPECT_EQ(ErrorOf(c).rfind("frame.tx_order:", 0), 0u);
  c = RadarConfig();
  c.processing.angle_fft_size = 60;
  EXPECT_EQ(ErrorOf(c).rfind("processing.angle_fft_size:", 0), 0u);
  c = RadarConfig();
  c.antenna.elevation_half_power_deg = 90;
  EXPECT_EQ(ErrorOf(c).rfind("antenna.elevation_half_power_deg:", 0), 0u);
  c = RadarConfig();
  c.profile.hpf2_corner_khz = 0;
  EXPECT_EQ(ErrorOf(c).rfind("profile.hpf2_corner_khz:", 0), 0u);
  c = RadarConfig();
  c.if_chain.passband_fraction = 1.2;
  EXPECT_EQ(ErrorOf(c).rfind("if_chain.passband_fraction:", 0), 0u);
}

TEST(RadarConfig, CfarModeNames) {
  CfarMode mode;
  ASSERT_TRUE(ParseCfarMode("caso", &mode));
  EXPECT_EQ(mode, CfarMode::kCaso);
  EXPECT_FALSE(ParseCfarMode("CAXX", &mode));
}

}  // namespace
}  // namespace millimap
