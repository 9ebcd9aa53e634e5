#include "tools/experiments/semantic_tables.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "sim/core/number_text.h"

namespace millimap::experiments {

using models::ClassifierKind;

const std::map<ClassifierKind, PaperSurfaceFigure>& PaperSurfaceAccuracy() {
  static const std::map<ClassifierKind, PaperSurfaceFigure> figures = {
      {ClassifierKind::kCnn, {0.92, 0.80}}, {ClassifierKind::kMlp, {0.90, 0.74}},
      {ClassifierKind::kRf, {0.86, 0.67}},  {ClassifierKind::kSvm, {0.82, 0.67}},
      {ClassifierKind::kKnn, {0.83, 0.67}}, {ClassifierKind::kRsa, {0.67, 0.50}}};
  return figures;
}

std::string DatasetCsvRow(const std::string& split, const SoiDataset& d) {
  std::ostringstream s;
  const auto counts = d.CountByClass();
  s << split << "," << d.samples.size() << "," << d.num_groups;
  for (size_t c = 0; c < counts.size(); ++c) s << "," << counts[c];
  return s.str() + "\n";
}

std::string ConfusionCsv(const ClassificationReport& r) {
  std::ostringstream s;
  s << "truth";
  for (const std::string& name : r.class_names) s << "," << name;
  s << ",unknown\n";
  for (size_t t = 0; t < r.class_names.size(); ++t) {
    s << r.class_names[t];
    for (long n : r.confusion[t]) s << "," << n;
    s << "\n";
  }
  return s.str();
}

std::string ConfusionMarkdown(const ClassificationReport& r) {
  std::ostringstream s;
  s << "| truth \\ predicted |";
  for (const std::string& name : r.class_names) s << " " << name << " |";
  s << "\n|---|";
  for (size_t i = 0; i < r.class_names.size(); ++i) s << "---|";
  s << "\n";
  for (size_t t = 0; t < r.class_names.size(); ++t) {
    s << "| " << r.class_names[t] << " |";
    for (size_t p = 0; p < r.class_names.size(); ++p) s << " " << r.confusion[t][p] << " |";
    s << "\n";
  }
  return s.str();
}

std::string Percent(double fraction) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f %%", 100 * fraction);
  return s;
}

ClassifierTables TabulateClassifiers(const std::vector<ClassifierRow>& rows) {
  ClassifierTables t;
  t.csv =
      "classifier,split,accuracy,macro_f1,open_set_accuracy,known_called_unknown,"
      "out_of_set,out_of_set_detected,auroc,stop_accuracy,stop_macro_f1,"
      "stop_known_called_unknown,stop_out_of_set_detected,stop_auroc,"
      "stop_detected_at_5pct_rejected,paper_accuracy\n";
  t.accuracy_md =
      "| classifier | cross-floor accuracy | macro-F1 | per stop: accuracy | macro-F1 "
      "| cross-building accuracy | macro-F1 | per stop: accuracy | macro-F1 "
      "| paper (unseen floor / unseen building) |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  t.unknown_md =
      "| classifier | split | known called unknown | out-of-set detected | AUROC "
      "| per stop: known called unknown | out-of-set detected | AUROC | detected at 5 % "
      "rejected |\n|---|---|---|---|---|---|---|---|---|\n";
  t.results = Json::array();
  if (rows.size() % 2 != 0) throw std::invalid_argument("TabulateClassifiers: rows not in pairs");
  for (size_t i = 0; i < rows.size(); i += 2) {
    const ClassifierRow& a = rows[i];
    const ClassifierRow& b = rows[i + 1];
    if (a.Name() != b.Name() || a.split != "cross_floor" || b.split != "cross_building") {
      throw std::invalid_argument(
          "TabulateClassifiers: expected a cross_floor then a cross_building row per classifier");
    }
    const PaperSurfaceFigure paper = PaperSurfaceAccuracy().at(a.kind);
    const std::string name = a.Name();
    for (const ClassifierRow* r : {&a, &b}) {
      const models::SurfaceEvaluation& e = r->evaluation;
      const std::string paper_figure =
          r->paper ? FormatFixed(r == &a ? paper.floor : paper.building, 3) : "";
      t.csv += name + "," + r->split + "," + FormatFixed(e.closed_set.accuracy, 3) + "," +
               FormatFixed(e.closed_set.macro_f1, 3) + "," + FormatFixed(e.open_set.accuracy, 3) +
               "," + FormatFixed(e.known_rejected_rate, 3) + "," + std::to_string(e.out_of_set) +
               "," + FormatFixed(e.detection_rate, 3) + "," + FormatFixed(e.auroc, 3) + "," +
               FormatFixed(e.stops.closed_set.accuracy, 3) + "," +
               FormatFixed(e.stops.closed_set.macro_f1, 3) + "," +
               FormatFixed(e.stops.known_rejected_rate, 3) + "," +
               FormatFixed(e.stops.detection_rate, 3) + "," + FormatFixed(e.stops.auroc, 3) + "," +
               FormatFixed(e.stops.detection_at_5pct, 3) + "," + paper_figure + "\n";
      t.results.push_back({{"classifier", name}, {"split", r->split}, {"evaluation", e.ToJson()}});
      t.unknown_md += "| " + name + " | " + (r == &a ? "cross-floor" : "cross-building") + " | " +
                      Percent(e.known_rejected_rate) + " | " + Percent(e.detection_rate) + " | " +
                      FormatFixed(e.auroc, 3) + " | " + Percent(e.stops.known_rejected_rate) +
                      " | " + Percent(e.stops.detection_rate) + " | " +
                      FormatFixed(e.stops.auroc, 3) + " | " + Percent(e.stops.detection_at_5pct) +
                      " |\n";
    }
    const models::SurfaceEvaluation& ea = a.evaluation;
    const models::SurfaceEvaluation& eb = b.evaluation;
    t.accuracy_md += "| " + name + " | " + FormatFixed(ea.closed_set.accuracy, 3) + " | " +
                     FormatFixed(ea.closed_set.macro_f1, 3) + " | " +
                     FormatFixed(ea.stops.closed_set.accuracy, 3) + " | " +
                     FormatFixed(ea.stops.closed_set.macro_f1, 3) + " | " +
                     FormatFixed(eb.closed_set.accuracy, 3) + " | " +
                     FormatFixed(eb.closed_set.macro_f1, 3) + " | " +
                     FormatFixed(eb.stops.closed_set.accuracy, 3) + " | " +
                     FormatFixed(eb.stops.closed_set.macro_f1, 3) + " | " +
                     (a.paper ? FormatFixed(paper.floor, 3) + " / " + FormatFixed(paper.building, 3)
                              : std::string("not in the paper")) +
                     " |\n";
  }
  return t;
}

}  // namespace millimap::experiments
