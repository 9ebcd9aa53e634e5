#pragma once
// A TI mmWave SDK demo UART capture (ti_uart_frame.h) into a Recording, under the data contract
// of sim/recording/README.md:
//   - radar frames: the detected points, remapped from TI's sensor axes (x right, y forward,
//     z up) to REP-103 (x forward, y left, z up): (x, y, z) = (y_TI, -x_TI, z_TI); velocity
//     radial, + away (TI's sign); SDK 2.x velocity = dopplerIdx x the velocity resolution; the
//     SNR from SDK 3.x side info (cell over CFAR noise, 0.1 dB units) where present. SDK 2.x
//     frames carry no SNR (peakVal is a detection-matrix value, not a ratio): snr_db is then
//     not written.
//   - profiles: the range profile TLV, Q9 log2 units summed over the virtual channels,
//     converted to dB = 20 log10(2) Q9 / 512, bin k at k x range_bin_m; label "other".
// The capture has no clock: frame i is at (frameNumber_i - frameNumber_0) x the frame period.
// The radar is the body (extrinsic identity); there are no poses (radar ego-motion can make
// odometry afterwards).
//
// Bytes before the first magic word (a capture started mid-frame) are skipped and counted.
// A frame cut short, one whose length does not lead to the next magic word, or whose frame
// number goes back is an InputError naming the file and offset; with `salvage` it is dropped
// (the scan resumes at the next magic word) and counted.

#include <cstdint>
#include <string>

#include "sim/recording/recording.h"

namespace millimap {

struct TiUartImportOptions {
  std::string capture;                   // the UART capture file
  std::string cfg_path;                  // the .cfg it ran with (written to the header)
  double frame_period_s = 0;             // frameCfg periodicity, s
  double range_bin_m = 0;                // c fs / (2 S N_fft), m per range-FFT bin
  double velocity_resolution_mps = 0;    // lambda / (2 N_loops N_tx T_chirp), m/s per bin
  int range_fft_size = 0;                // bins of the range profile (0: not checked)
  bool salvage = false;

  bool IsValid(std::string* error) const;
};

struct TiUartImportResult {
  RecordingHeader header;
  uint64_t frames = 0;
  uint64_t dropped_frames = 0;         // salvage only
  std::string first_drop;              // why the first was dropped
  uint64_t skipped_leading_bytes = 0;  // before the first magic word
  uint64_t skipped_tlvs = 0;           // TLVs of types not imported
  int sdk_major = 0;                   // of the first frame
  uint32_t platform = 0;
};

TiUartImportResult ImportTiUart(const TiUartImportOptions& options, const std::string& out_dir);

}  // namespace millimap
