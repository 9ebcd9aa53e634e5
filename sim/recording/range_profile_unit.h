#pragma once
// The one quantity of a Recording's profiles stream, simulated (sim/simulation/survey_simulation.h)
// and imported (sim/recording/import/ti_uart_import.h) alike, as its header's `unit`: TI's
// range profile in dB (sim/recording/README.md, "Range profiles").

namespace millimap {

constexpr const char* kRangeProfileUnit = "dB (TI range profile: 20 log10(2) Q9 / 512)";

}  // namespace millimap
