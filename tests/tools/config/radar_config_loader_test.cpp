#include "tools/config/radar_config_loader.h"

#include <gtest/gtest.h>

#include "sim/core/error.h"
#include "sim/radar/config/ti_cfg_import.h"
#include "tests/support/input_error.h"

namespace millimap::config {
namespace {

// The one-line error of parsing `text`'s simulation section as radar.yaml ("" when it parses).
std::string SimulationErrorOf(const std::string& text) {
  return testing::InputErrorOf(
      [&] { ParseRadarSimulatorOptions(ConfigNode::FromString(text, "radar.yaml")); });
}

std::string ErrorOf(const std::string& text) {
  return testing::InputErrorOf([&] { ParseRadarConfig(text, "radar.yaml"); });
}

void ExpectSame(const RadarConfig& a, const RadarConfig& b) {
  // The YAML writer prints every field; equal text means equal configurations.
  EXPECT_EQ(RadarConfigToYaml(a), RadarConfigToYaml(b));
}

TEST(RadarConfigLoader, BundledFileHoldsTheDefaults) {
  const RadarConfig c =
      LoadRadarConfig(std::string(MILLIMAP_SOURCE_DIR) + "/configs/radar/awr1443.yaml");
  ExpectSame(c, RadarConfig());
  EXPECT_EQ(c.profile.adc_samples, 240);
}

// configs/radar/radarhd.yaml: RadarHD's radarhd_config.xml (its profile, frame and channels),
// the image on, and the mount of its rig.
TEST(RadarConfigLoader, BundledRadarhdFileHoldsRadarhdsProfile) {
  const std::string path = std::string(MILLIMAP_SOURCE_DIR) + "/configs/radar/radarhd.yaml";
  const RadarConfig c = LoadRadarConfig(path);
  EXPECT_EQ(c.profile.adc_samples, 512);
  EXPECT_DOUBLE_EQ(c.profile.sample_rate_ksps, 9121);
  EXPECT_DOUBLE_EQ(c.profile.slope_mhz_per_us, 63.343);
  EXPECT_DOUBLE_EQ(c.profile.idle_time_us, 10);
  EXPECT_DOUBLE_EQ(c.profile.adc_start_time_us, 6);
  EXPECT_DOUBLE_EQ(c.profile.ramp_end_time_us, 63.14);
  EXPECT_EQ(c.frame.tx_order, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(c.frame.loops, 64);
  EXPECT_DOUBLE_EQ(c.frame.period_ms, 50);
  EXPECT_TRUE(c.range_azimuth_image.enabled);
  EXPECT_EQ(c.range_azimuth_image.azimuth_tx, (std::vector<int>{0, 2}));
  EXPECT_DOUBLE_EQ(c.range_azimuth_image.magnitude_threshold, 0.05);
  EXPECT_EQ(c.range_azimuth_image.skipped_bins, 6);
  EXPECT_EQ(c.sensor, "TI 3TX/4RX single-chip radar (RadarHD's rig)");
  EXPECT_NEAR(c.RangeBinSize() * 511, 21.54, 0.01);  // RadarHD's MAX_RANGE: 21.59
  const auto mount = LoadRadarExtrinsic(path);
  ASSERT_TRUE(mount);
  EXPECT_EQ(mount->Numbers(), (std::vector<double>{0.1, 0, 0.35, 0, 0, 0, 1}));
  EXPECT_FALSE(ParseRadarExtrinsic(ConfigNode::FromString("profile: {}", "r.yaml")));
  EXPECT_NE(ErrorOf("range_azimuth_image: {enabled: true, azimuth_tx: [1]}")
                .find("key 'range_azimuth_image.azimuth_tx'"),
            std::string::npos);
}

TEST(RadarConfigLoader, BundledSimulationSectionHoldsTheSimulatorDefaults) {
  const RadarSimulatorOptions o =
      LoadRadarSimulatorOptions(std::string(MILLIMAP_SOURCE_DIR) + "/configs/radar/awr1443.yaml");
  const RadarSimulatorOptions d;
  EXPECT_EQ(o.tracer.max_bounces, d.tracer.max_bounces);
  EXPECT_EQ(o.tracer.max_interactions, d.tracer.max_interactions);
  EXPECT_DOUBLE_EQ(o.tracer.beam.spacing_deg, d.tracer.beam.spacing_deg);
  EXPECT_DOUBLE_EQ(o.tracer.beam.azimuth_span_deg, d.tracer.beam.azimuth_span_deg);
  EXPECT_DOUBLE_EQ(o.tracer.beam.elevation_span_deg, d.tracer.beam.elevation_span_deg);
  EXPECT_DOUBLE_EQ(o.tracer.max_range_m, d.tracer.max_range_m);
  EXPECT_DOUBLE_EQ(o.tracer.min_relative_power, d.tracer.min_relative_power);
  EXPECT_DOUBLE_EQ(o.tracer.polarization_deg, d.tracer.polarization_deg);
  EXPECT_EQ(o.tracer.specular, d.tracer.specular);
  EXPECT_EQ(o.tracer.diffuse, d.tracer.diffuse);
  EXPECT_EQ(o.tracer.transmission, d.tracer.transmission);
  EXPECT_DOUBLE_EQ(o.tracer.diffuse_lobe_alpha, d.tracer.diffuse_lobe_alpha);
  EXPECT_DOUBLE_EQ(o.ghost.ghost_distance_m, d.ghost.ghost_distance_m);
  EXPECT_DOUBLE_EQ(o.ghost.opaque_below_db, d.ghost.opaque_below_db);
  EXPECT_DOUBLE_EQ(o.min_path_snr_db, d.min_path_snr_db);
  EXPECT_EQ(o.layered_spectra, d.layered_spectra);
}

TEST(RadarConfigLoader, SimulationSectionErrorsNameTheKey) {
  EXPECT_EQ(ParseRadarSimulatorOptions(
                ConfigNode::FromString("simulation:\n  min_path_snr_db: -40\n", "radar.yaml"))
                .min_path_snr_db,
            -40);
  EXPECT_EQ(SimulationErrorOf("simulation:\n  max_bounces: 0\n"),
            "radar.yaml:2: key 'simulation.max_bounces': must be in [1, 8]");
  EXPECT_EQ(SimulationErrorOf("simulation:\n  min_path_snr_db: .nan\n"),
            "radar.yaml:2: key 'simulation.min_path_snr_db': must be a finite number");
  // The geometric label's keys, from GeometricGhostFields().
  EXPECT_EQ(SimulationErrorOf("simulation:\n  ghost_distance_m: 0\n"),
            "radar.yaml:2: key 'simulation.ghost_distance_m': must be > 0 m");
  EXPECT_EQ(SimulationErrorOf("simulation:\n\n  opaque_below_db: 3\n"),
            "radar.yaml:3: key 'simulation.opaque_below_db': must be <= 0 dB");
  EXPECT_EQ(SimulationErrorOf("simulation:\n  beam_spacing_deg: 0\n")
                .rfind("radar.yaml:2: key 'simulation.beam_spacing_deg'", 0),
            0u);
}

TEST(RadarConfigLoader, WriterRoundTrips) {
  RadarConfig c;
  c.profile.slope_mhz_per_us = 60.012;
  c.frame.tx_order = {0, 1, 2};
  c.channels.tx_mask = 7;
  c.cfar_range.mode = CfarMode::kOs;
  c.cfar_doppler.enabled = true;
  c.profile.hpf1_corner_khz = 700;
  c.profile.hpf2_corner_khz = 2800;
  c.if_chain.passband_fraction = 0.8;
  c.if_chain.alias_rejection_db = 45;
  c.antenna.azimuth_half_power_deg = 35;
  c.antenna.elevation_half_power_deg = 11.5;
  c.antenna.tx_positions_half_wavelengths[1] = {0, -2.5, 1};
  c.sensing_radius_m = 4.5;
  const RadarConfig back = ParseRadarConfig(RadarConfigToYaml(c), "written.yaml");
  ExpectSame(back, c);
  EXPECT_EQ(back.cfar_range.mode, CfarMode::kOs);
  EXPECT_DOUBLE_EQ(back.antenna.tx_positions_half_wavelengths[1].y(), -2.5);
  EXPECT_TRUE(back.cfar_doppler.enabled);
  EXPECT_DOUBLE_EQ(back.profile.hpf2_corner_khz, 2800);
  EXPECT_DOUBLE_EQ(back.if_chain.alias_rejection_db, 45);
  EXPECT_DOUBLE_EQ(back.antenna.elevation_half_power_deg, 11.5);
}

TEST(RadarConfigLoader, ImportedCfgWritesAsLoadableYaml) {
  const TiCfgImport imported = ImportTiCfgFile(std::string(MILLIMAP_SOURCE_DIR) +
                                               "/tests/sim/radar/data/awr1443_best_range_res.cfg");
  ExpectSame(ParseRadarConfig(RadarConfigToYaml(imported.config), "imported.yaml"),
             imported.config);
}

TEST(RadarConfigLoader, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(ErrorOf("cfar_range:\n  mode: CAXX\n"),
            "radar.yaml:2: key 'cfar_range.mode': unknown CFAR mode 'CAXX'; expected CA, CAGO, "
            "CASO or OS");
  EXPECT_EQ(
      ErrorOf("profile:\n  slope: 3\n").rfind("radar.yaml:2: key 'profile.slope': unknown key", 0),
      0u);
  EXPECT_EQ(ErrorOf("profile:\n  adc_samples: many\n"),
            "radar.yaml:2: key 'profile.adc_samples': expected an integer, got 'many'");
  // IsValid's findings get the line of the key they name.
  EXPECT_EQ(ErrorOf("frame:\n  loops: 16\nprofile:\n  adc_samples: 256\n")
                .rfind("radar.yaml:4: key 'profile.adc_samples': the ADC window ends at", 0),
            0u)
      << ErrorOf("frame:\n  loops: 16\nprofile:\n  adc_samples: 256\n");
  EXPECT_EQ(
      ErrorOf("antenna:\n  tx_positions_half_wavelengths: [[0, 0, 0], [0, -90, 1], [0, -4, 0]]\n")
          .rfind("radar.yaml:2: key 'antenna.tx_positions_half_wavelengths[1]': outside the board",
                 0),
      0u);
}

}  // namespace
}  // namespace millimap::config
