#include "models/options/sidecar_fields.h"

namespace millimap::models {
namespace {

using E = EpochMetrics;

FieldTable<E> MetricsHead() {
  return {Field("epoch", &E::epoch, AtLeast(0), ""), Field("step", &E::step, AtLeast(0), ""),
          Field("loss_g", &E::loss_g, AnyValue(), "")};
}

FieldTable<E> ReconstructionMetrics() {
  return {Field("loss_d", &E::loss_d, AnyValue(), ""),
          Field("val_iou_occupied", &E::val_iou_occupied, AnyValue(), ""),
          Field("val_patch_iou", &E::val_patch_iou, AnyValue(), "")};
}

FieldTable<E> UpsamplerMetrics() {
  return {Field("val_chamfer_m", &E::val_chamfer_m, AnyValue(), ""),
          Field("val_modified_hausdorff_m", &E::val_modified_hausdorff_m, AnyValue(), ""),
          Field("threshold", &E::threshold, AnyValue(), "")};
}

FieldTable<E> MetricsTail() { return {Field("elapsed_s", &E::elapsed_s, AnyValue(), "")}; }

}  // namespace

const FieldTable<DatasetInfo>& DatasetInfoFields() {
  using D = DatasetInfo;
  static const FieldTable<D> table = {
      Field("path", &D::path, AnyValue(), ""),
      Field("train_pairs", &D::train_pairs, AtLeast(0), ""),
      Field("test_pairs", &D::test_pairs, AtLeast(0), ""),
      Field("manifest_fnv1a", &D::manifest_fnv1a, AnyValue(), ""),
  };
  return table;
}

const FieldTable<ModelProgress>& ModelProgressFields() {
  using P = ModelProgress;
  static const FieldTable<P> table = {
      Field("epoch", &P::epoch, AtLeast(0), ""),
      Field("step", &P::step, AtLeast(0), ""),
      Field("total_steps", &P::total_steps, AtLeast(0), ""),
      Field("elapsed_s", &P::elapsed_s, AnyValue(), ""),
      Field("finished", &P::finished, AnyValue(), ""),
  };
  return table;
}

const FieldTable<EpochMetrics>& EpochMetricsFields(ModelKind kind) {
  static const FieldTable<E> upsampler = Join({MetricsHead(), UpsamplerMetrics(), MetricsTail()});
  static const FieldTable<E> other = Join({MetricsHead(), ReconstructionMetrics(), MetricsTail()});
  return kind == ModelKind::kUpsampler ? upsampler : other;
}

const FieldTable<EpochMetrics>& AnyEpochMetricsFields() {
  static const FieldTable<E> table =
      Join({MetricsHead(), ReconstructionMetrics(), UpsamplerMetrics(), MetricsTail()});
  return table;
}

}  // namespace millimap::models
