#pragma once
// Import of a TI mmWave SDK CLI configuration (.cfg, the text the TI demo and the ROS driver send
// to the sensor) into a RadarConfig. Read: profileCfg (with its two IF high-pass corners),
// chirpCfg, frameCfg, channelCfg, cfarCfg (SDK 1.x with 7 values, 2.x with a leading subFrameIdx,
// 3.x with a trailing peak-grouping flag; the Doppler pass is on only when a procDirection 1
// line is present) and multiObjBeamForming. Other commands (sensorStop, adcCfg, guiMonitor, ...) do
// not change the simulation; they are listed in `ignored_commands`. Antennas, link budget and the
// sensing radius keep their defaults (a .cfg does not hold them). Errors are InputErrors naming the
// file and line.

#include <string>
#include <vector>

#include "sim/radar/config/radar_config.h"

namespace millimap {

struct TiCfgImport {
  RadarConfig config;
  std::vector<std::string> ignored_commands;  // "line N: name"
};

// Parses .cfg text; `name` stands for the file in errors.
TiCfgImport ImportTiCfgText(const std::string& text, const std::string& name);
// Reads and parses a .cfg file.
TiCfgImport ImportTiCfgFile(const std::string& path);

// The figures TI's mmWave demo visualizer prints in the header of a generated .cfg:
//   range resolution  = round(c / (2 S T_adc), 3 decimals)      (Sweep_BW = S T_adc);
//   max range          the visualizer's slider value; it sets the sample count as
//                      N = 16 floor(R_max / (0.8 dR 16)), so a given N comes from every
//                      R_max in [0.8 dR N, 0.8 dR (N + 16)); we report the top of that range on
//                      the slider's 0.01 m grid (for 240 samples and dR 0.044: 9.01 m);
//   max velocity       = floor(c / (4 f0 N_tx T_chirp), 2 decimals)  (f0 = start frequency);
//   velocity resolution = ceil(2 v_max / loops, 2 decimals).
// The physics behind them is RadarConfig::RangeResolution / MaxRange / MaxVelocity.
struct TiVisualizerFigures {
  double range_resolution_m = 0;
  double max_range_m = 0;
  double max_velocity_mps = 0;
  double velocity_resolution_mps = 0;
};
TiVisualizerFigures ComputeTiVisualizerFigures(const RadarConfig& config);

}  // namespace millimap
