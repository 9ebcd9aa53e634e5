#pragma once
// The field table of RadarConfig (sim/core/field_table.h): each key of the radar YAML
// (configs/radar/awr1443.yaml), the member it fills, its rule and the comment the written file
// gives it (the TI mmWave SDK field it mirrors, its unit and source). RadarConfig::IsValid
// checks the rules; tools/config/radar_config_loader reads and writes with it.

#include "sim/core/field_table.h"
#include "sim/radar/config/radar_config.h"

namespace millimap {

// cfar_range and cfar_doppler share this one.
const FieldTable<CfarConfig>& CfarConfigFields();
const FieldTable<RadarConfig>& RadarConfigFields();

}  // namespace millimap
