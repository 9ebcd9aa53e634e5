#include "sim/recording/imu_file.h"

#include "sim/core/error.h"
#include "sim/core/number_text.h"

namespace millimap {

std::string FormatImuSamples(const std::vector<ImuSample>& samples) {
  std::string text;
  for (const ImuSample& s : samples) {
    std::string line;
    for (double v : {s.t, s.wx, s.wy, s.wz, s.ax, s.ay, s.az}) {
      if (!line.empty()) line += ' ';
      line += FormatNumber(v);
    }
    text += line + "\n";
  }
  return text;
}

std::vector<ImuSample> ParseImuSamples(const std::string& text, const std::string& file,
                                       long expected_count) {
  std::vector<ImuSample> samples;
  ForEachLine(text, [&](std::string_view line, int line_number) {
    const auto tokens = SplitWhitespace(line);
    if (tokens.empty() || tokens[0].front() == '#') return;
    const std::string where = file + ":" + std::to_string(line_number);
    RequireInput(tokens.size() == 7, where,
                 "expected 7 numbers 't wx wy wz ax ay az', got " + std::to_string(tokens.size()));
    double v[7];
    for (int i = 0; i < 7; ++i) {
      const auto number = ParseNumber(tokens[i]);
      RequireInput(number.has_value(), where,
                   "field " + std::to_string(i + 1) + " '" + std::string(tokens[i]) +
                       "' is not a finite number");
      v[i] = *number;
    }
    RequireInput(samples.empty() || v[0] >= samples.back().t, where,
                 "time " + FormatNumber(v[0]) + " is earlier than the line before");
    samples.push_back(ImuSample{v[0], v[1], v[2], v[3], v[4], v[5], v[6]});
  });
  if (expected_count >= 0 && samples.size() != static_cast<size_t>(expected_count)) {
    ThrowInputError(file, "holds " + std::to_string(samples.size()) +
                              " IMU samples, the header says " + std::to_string(expected_count));
  }
  return samples;
}

}  // namespace millimap
