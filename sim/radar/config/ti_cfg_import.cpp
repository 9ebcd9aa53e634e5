#include "sim/radar/config/ti_cfg_import.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "sim/core/error.h"

namespace millimap {
namespace {

struct Line {
  std::string where;  // "file:line: command"
  std::vector<std::string> values;
};

double Number(const Line& line, size_t i) {
  const std::string& text = line.values[i];
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(value)) {
    ThrowInputError(line.where,
                    "value " + std::to_string(i + 1) + " '" + text + "' is not a number");
  }
  return value;
}

int Integer(const Line& line, size_t i) {
  const double value = Number(line, i);
  if (value != std::floor(value)) {
    ThrowInputError(line.where, "value " + std::to_string(i + 1) + " '" + line.values[i] +
                                    "' is not an integer");
  }
  return static_cast<int>(value);
}

void RequireCount(const Line& line, std::initializer_list<size_t> counts) {
  std::string expected;
  for (size_t c : counts) {
    if (line.values.size() == c) return;
    expected += (expected.empty() ? "" : " or ") + std::to_string(c);
  }
  ThrowInputError(line.where,
                  "expected " + expected + " values, got " + std::to_string(line.values.size()));
}

void ReadCfar(const Line& line, RadarConfig* config) {
  RequireCount(line, {7, 8, 9});
  const size_t o = line.values.size() == 7 ? 0 : 1;  // SDK 2.x+: leading subFrameIdx
  const int direction = Integer(line, o + 0);
  if (direction != 0 && direction != 1) {
    ThrowInputError(line.where, "procDirection must be 0 (range) or 1 (Doppler)");
  }
  CfarConfig& c = direction == 0 ? config->cfar_range : config->cfar_doppler;
  const int mode = Integer(line, o + 1);
  if (mode < 0 || mode > 2) {
    ThrowInputError(line.where,
                    "averageMode " + std::to_string(mode) + " is unknown (0 CA, 1 CAGO, 2 CASO)");
  }
  c.enabled = true;
  c.mode = static_cast<CfarMode>(mode);
  c.window = Integer(line, o + 2);
  c.guard = Integer(line, o + 3);
  c.noise_divide_shift = Integer(line, o + 4);
  c.cyclic = Integer(line, o + 5) != 0;
  c.threshold_ti = Number(line, o + 6);
}

// profileCfg's hpfCornerFreq code (0..3) as the corner in kHz (TI mmwavelink rlProfileCfg_t:
// HPF1 175, 235, 350, 700 kHz; HPF2 350, 700, 1400, 2800 kHz).
double HighPassCorner(const Line& line, size_t i, std::initializer_list<double> corners_khz) {
  const int code = Integer(line, i);
  if (code < 0 || code >= static_cast<int>(corners_khz.size())) {
    ThrowInputError(line.where, "value " + std::to_string(i + 1) + " (hpfCornerFreq" +
                                    (i == 11 ? "1" : "2") + ") must be 0, 1, 2 or 3, got " +
                                    line.values[i]);
  }
  return corners_khz.begin()[code];
}

}  // namespace

TiCfgImport ImportTiCfgText(const std::string& text, const std::string& name) {
  TiCfgImport result;
  RadarConfig& config = result.config;
  // A Doppler-direction CFAR pass runs only where a cfarCfg line with procDirection 1 asks.
  config.cfar_doppler.enabled = false;
  std::map<int, int> chirp_tx;  // chirp index -> TX index
  int chirp_start = -1, chirp_end = -1;
  std::string where_frame;
  std::istringstream in(text);
  std::string raw;
  for (int number = 1; std::getline(in, raw); ++number) {
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    std::istringstream words(raw);
    std::string command;
    if (!(words >> command) || command[0] == '%') continue;
    Line line;
    line.where = name + ":" + std::to_string(number) + ": " + command;
    for (std::string w; words >> w;) line.values.push_back(w);
    if (command == "profileCfg") {
      RequireCount(line, {14});
      ChirpProfile& p = config.profile;
      p.start_frequency_ghz = Number(line, 1);
      p.idle_time_us = Number(line, 2);
      p.adc_start_time_us = Number(line, 3);
      p.ramp_end_time_us = Number(line, 4);
      p.slope_mhz_per_us = Number(line, 7);
      p.adc_samples = Integer(line, 9);
      p.sample_rate_ksps = Number(line, 10);
      p.hpf1_corner_khz = HighPassCorner(line, 11, {175, 235, 350, 700});
      p.hpf2_corner_khz = HighPassCorner(line, 12, {350, 700, 1400, 2800});
      p.rx_gain_db = Number(line, 13);
    } else if (command == "chirpCfg") {
      RequireCount(line, {8});
      const int mask = Integer(line, 7);
      int tx = -1;
      for (int b = 0; b < 3; ++b) {
        if (mask == (1 << b)) tx = b;
      }
      if (tx < 0) {
        ThrowInputError(line.where, "txEnableMask " + line.values[7] +
                                        " must enable exactly one TX (1, 2 or 4) for TDM-MIMO");
      }
      for (int i = Integer(line, 0); i <= Integer(line, 1); ++i) chirp_tx[i] = tx;
    } else if (command == "frameCfg") {
      RequireCount(line, {7});
      chirp_start = Integer(line, 0);
      chirp_end = Integer(line, 1);
      config.frame.loops = Integer(line, 2);
      config.frame.period_ms = Number(line, 4);
      where_frame = line.where;
    } else if (command == "channelCfg") {
      RequireCount(line, {3});
      config.channels.rx_mask = Integer(line, 0);
      config.channels.tx_mask = Integer(line, 1);
    } else if (command == "cfarCfg") {
      ReadCfar(line, &config);
    } else if (command == "peakGrouping") {
      // SDK 1.x: groupingMode rangeDimEn dopplerDimEn startRangeIdx endRangeIdx (2.x and later
      // lead with subFrameIdx); the index range is left to the sensing radius.
      RequireCount(line, {5, 6});
      const size_t o = line.values.size() - 5;
      config.processing.peak_grouping_range = Integer(line, o + 1) != 0;
      config.processing.peak_grouping_doppler = Integer(line, o + 2) != 0;
      config.processing.peak_grouping =
          Integer(line, o) != 0 &&
          (config.processing.peak_grouping_range || config.processing.peak_grouping_doppler);
    } else if (command == "multiObjBeamForming") {
      RequireCount(line, {2, 3});
      const size_t o = line.values.size() - 2;
      if (Integer(line, o) != 0)
        config.processing.multi_peak_fraction = Number(line, o + 1);
      else
        config.processing.multi_peak_fraction = 1.0;  // off: the strongest peak only
    } else {
      result.ignored_commands.push_back("line " + std::to_string(number) + ": " + command);
    }
  }
  if (chirp_start >= 0) {
    config.frame.tx_order.clear();
    for (int i = chirp_start; i <= chirp_end; ++i) {
      if (!chirp_tx.count(i)) {
        ThrowInputError(where_frame, "chirp " + std::to_string(i) + " has no chirpCfg");
      }
      config.frame.tx_order.push_back(chirp_tx[i]);
    }
  }
  std::string error;
  if (!config.IsValid(&error))
    ThrowInputError(name, "the imported configuration is invalid: " + error);
  return result;
}

TiCfgImport ImportTiCfgFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) ThrowInputError(path, "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return ImportTiCfgText(text.str(), path);
}

TiVisualizerFigures ComputeTiVisualizerFigures(const RadarConfig& config) {
  auto floor_to = [](double x, double step) { return std::floor(x / step + 1e-9) * step; };
  auto ceil_to = [](double x, double step) { return std::ceil(x / step - 1e-9) * step; };
  TiVisualizerFigures f;
  // The visualizer uses c = 3e8 m/s.
  const double c = 3e8;
  f.range_resolution_m = std::round(c / (2.0 * config.AdcBandwidthHz()) * 1000.0) / 1000.0;
  // Top of [0.8 dR N, 0.8 dR (N + 16)) on the 0.01 m grid (strictly below the end).
  const double end = 0.8 * f.range_resolution_m * (config.profile.adc_samples + 16);
  f.max_range_m = ceil_to(end, 0.01) - 0.01;
  const double f0 = config.profile.start_frequency_ghz * 1e9;
  f.max_velocity_mps = floor_to(c / (4.0 * f0 * config.NumTx() * config.ChirpTime()), 0.01);
  f.velocity_resolution_mps = ceil_to(
      2.0 * c / (4.0 * f0 * config.NumTx() * config.ChirpTime()) / config.frame.loops, 0.01);
  return f;
}

}  // namespace millimap
