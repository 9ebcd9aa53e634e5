#pragma once
// The field tables (sim/core/field_table.h) of a model sidecar's records (model_sidecar.h):
// dataset:, progress: and each line of metrics:, each key spelled once for the sidecar's writer
// and tools/config's reader.

#include "models/options/model_sidecar.h"
#include "sim/core/field_table.h"

namespace millimap::models {

const FieldTable<DatasetInfo>& DatasetInfoFields();
const FieldTable<ModelProgress>& ModelProgressFields();
// The keys a metrics line of a `kind` model has, in order.
const FieldTable<EpochMetrics>& EpochMetricsFields(ModelKind kind);
// Every key a metrics line of any kind may have (what a reader accepts).
const FieldTable<EpochMetrics>& AnyEpochMetricsFields();

}  // namespace millimap::models
