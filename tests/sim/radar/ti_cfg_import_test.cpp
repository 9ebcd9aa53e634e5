#include "sim/radar/config/ti_cfg_import.h"

#include <gtest/gtest.h>

#include "sim/core/error.h"
#include "tests/support/input_error.h"

namespace millimap {
namespace {

const std::string kCfg =
    std::string(MILLIMAP_SOURCE_DIR) + "/tests/sim/radar/data/awr1443_best_range_res.cfg";

std::string ErrorOf(const std::string& text) {
  return testing::InputErrorOf([&] { ImportTiCfgText(text, "x.cfg"); });
}

TEST(TiCfgImport, BestRangeResolutionProfileGivesTheVisualizerFigures) {
  const TiCfgImport imported = ImportTiCfgFile(kCfg);
  const RadarConfig& c = imported.config;
  EXPECT_DOUBLE_EQ(c.profile.start_frequency_ghz, 77);
  EXPECT_DOUBLE_EQ(c.profile.slope_mhz_per_us, 70);
  EXPECT_EQ(c.profile.adc_samples, 240);
  EXPECT_DOUBLE_EQ(c.profile.sample_rate_ksps, 4884);
  EXPECT_DOUBLE_EQ(c.profile.rx_gain_db, 30);
  EXPECT_EQ(c.frame.tx_order, (std::vector<int>{0, 2}));
  EXPECT_EQ(c.frame.loops, 16);
  EXPECT_DOUBLE_EQ(c.frame.period_ms, 33.333);
  EXPECT_EQ(c.cfar_range.mode, CfarMode::kCaso);
  EXPECT_EQ(c.cfar_range.window, 8);
  EXPECT_EQ(c.cfar_range.guard, 4);
  EXPECT_EQ(c.cfar_range.noise_divide_shift, 3);
  EXPECT_DOUBLE_EQ(c.cfar_range.threshold_ti, 768);
  // Only a range-direction cfarCfg line: no Doppler pass.
  EXPECT_TRUE(c.cfar_range.enabled);
  EXPECT_FALSE(c.cfar_doppler.enabled);
  // profileCfg hpfCornerFreq1 0, hpfCornerFreq2 0: 175 kHz and 350 kHz.
  EXPECT_DOUBLE_EQ(c.profile.hpf1_corner_khz, 175);
  EXPECT_DOUBLE_EQ(c.profile.hpf2_corner_khz, 350);
  EXPECT_FALSE(imported.ignored_commands.empty());
  // peakGrouping 1 0 1 1 229 (SDK 1.x): detection-matrix grouping along Doppler only.
  EXPECT_TRUE(c.processing.peak_grouping);
  EXPECT_FALSE(c.processing.peak_grouping_range);
  EXPECT_TRUE(c.processing.peak_grouping_doppler);
  // The header of the file (written by TI's visualizer): 0.044 m, 9.01 m, 5.06 m/s, 0.64 m/s.
  const TiVisualizerFigures ti = ComputeTiVisualizerFigures(c);
  EXPECT_NEAR(ti.range_resolution_m, 0.044, 1e-9);
  EXPECT_NEAR(ti.max_range_m, 9.01, 1e-9);
  EXPECT_NEAR(ti.max_velocity_mps, 5.06, 1e-9);
  EXPECT_NEAR(ti.velocity_resolution_mps, 0.64, 1e-9);
  EXPECT_NEAR(c.RangeResolution(), 0.044, 0.0005);
}

TEST(TiCfgImport, HighPassCodesAndTheDopplerPassFollowTheCfg) {
  const RadarConfig c =
      ImportTiCfgText(
          "profileCfg 0 77 39 7 57.14 0 0 70 1 240 4884 3 2 30\ncfarCfg 1 0 4 2 3 1 512\n", "x.cfg")
          .config;
  EXPECT_DOUBLE_EQ(c.profile.hpf1_corner_khz, 700);
  EXPECT_DOUBLE_EQ(c.profile.hpf2_corner_khz, 1400);
  EXPECT_TRUE(c.cfar_doppler.enabled);
  EXPECT_EQ(c.cfar_doppler.mode, CfarMode::kCa);
  EXPECT_DOUBLE_EQ(c.cfar_doppler.threshold_ti, 512);
  EXPECT_NE(ErrorOf("profileCfg 0 77 39 7 57.14 0 0 70 1 240 4884 4 0 30\n").find("hpfCornerFreq1"),
            std::string::npos);
}

TEST(TiCfgImport, PeakGroupingDimensionsFollowTheirEnables) {
  const RadarConfig range_only = ImportTiCfgText("peakGrouping 1 1 0 1 229\n", "x.cfg").config;
  EXPECT_TRUE(range_only.processing.peak_grouping);
  EXPECT_TRUE(range_only.processing.peak_grouping_range);
  EXPECT_FALSE(range_only.processing.peak_grouping_doppler);
  // SDK 2.x and later lead with subFrameIdx; grouping mode 0 or no dimension turns it off.
  EXPECT_FALSE(
      ImportTiCfgText("peakGrouping -1 0 1 1 1 229\n", "x.cfg").config.processing.peak_grouping);
  EXPECT_FALSE(
      ImportTiCfgText("peakGrouping 1 0 0 1 229\n", "x.cfg").config.processing.peak_grouping);
}

TEST(TiCfgImport, ErrorsNameTheFileAndLine) {
  EXPECT_EQ(ErrorOf("% c\nprofileCfg 0 77 39\n"), "x.cfg:2: profileCfg: expected 14 values, got 3");
  EXPECT_EQ(ErrorOf("cfarCfg 0 5 8 4 3 0 768\n"),
            "x.cfg:1: cfarCfg: averageMode 5 is unknown (0 CA, 1 CAGO, 2 CASO)");
  EXPECT_EQ(ErrorOf("frameCfg 0 1 1x 0 33.3 1 0\n"),
            "x.cfg:1: frameCfg: value 3 '1x' is not a number");
  EXPECT_EQ(
      ErrorOf("chirpCfg 0 0 0 0 0 0 0 3\n"),
      "x.cfg:1: chirpCfg: txEnableMask 3 must enable exactly one TX (1, 2 or 4) for TDM-MIMO");
  // A valid line, but the ADC window (7 + 300 / 4.884 us) overruns the 57.14 us ramp.
  EXPECT_NE(
      ErrorOf("profileCfg 0 77 39 7 57.14 0 0 70 1 300 4884 0 0 30\n").find("profile.adc_samples"),
      std::string::npos);
  EXPECT_EQ(ErrorOf("").find("cannot"), std::string::npos);  // empty text: all defaults, valid
  try {
    ImportTiCfgFile("/nonexistent.cfg");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent.cfg: cannot open file");
  }
}

}  // namespace
}  // namespace millimap
