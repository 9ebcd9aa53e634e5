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
      "out_of_set,out_of_set_detected,paper_accuracy\n";
  t.accuracy_md =
      "| classifier | cross-floor accuracy | macro-F1 | cross-building accuracy "
      "| macro-F1 | paper (unseen floor / unseen building) |\n"
      "|---|---|---|---|---|---|\n";
  t.unknown_md =
      "| classifier | cross-floor: known called unknown | out-of-set "
      "detected | cross-building: known called unknown | out-of-set detected "
      "|\n|---|---|---|---|---|\n";
  t.results = Json::array();
  if (rows.size() % 2 != 0) throw std::invalid_argument("TabulateClassifiers: rows not in pairs");
  for (size_t i = 0; i < rows.size(); i += 2) {
    const ClassifierRow& a = rows[i];
    const ClassifierRow& b = rows[i + 1];
    if (a.kind != b.kind || a.split != "cross_floor" || b.split != "cross_building") {
      throw std::invalid_argument(
          "TabulateClassifiers: expected a cross_floor then a cross_building row per classifier");
    }
    const PaperSurfaceFigure paper = PaperSurfaceAccuracy().at(a.kind);
    const char* name = models::ToString(a.kind);
    for (const ClassifierRow* r : {&a, &b}) {
      const models::SurfaceEvaluation& e = r->evaluation;
      t.csv += std::string(name) + "," + r->split + "," + FormatFixed(e.closed_set.accuracy, 3) +
               "," + FormatFixed(e.closed_set.macro_f1, 3) + "," +
               FormatFixed(e.open_set.accuracy, 3) + "," + FormatFixed(e.known_rejected_rate, 3) +
               "," + std::to_string(e.out_of_set) + "," + FormatFixed(e.detection_rate, 3) + "," +
               FormatFixed(r == &a ? paper.floor : paper.building, 3) + "\n";
      t.results.push_back({{"classifier", name}, {"split", r->split}, {"evaluation", e.ToJson()}});
    }
    const models::SurfaceEvaluation& ea = a.evaluation;
    const models::SurfaceEvaluation& eb = b.evaluation;
    t.accuracy_md += std::string("| ") + name + " | " + FormatFixed(ea.closed_set.accuracy, 3) +
                     " | " + FormatFixed(ea.closed_set.macro_f1, 3) + " | " +
                     FormatFixed(eb.closed_set.accuracy, 3) + " | " +
                     FormatFixed(eb.closed_set.macro_f1, 3) + " | " + FormatFixed(paper.floor, 3) +
                     " / " + FormatFixed(paper.building, 3) + " |\n";
    t.unknown_md += std::string("| ") + name + " | " + Percent(ea.known_rejected_rate) + " | " +
                    Percent(ea.detection_rate) + " | " + Percent(eb.known_rejected_rate) + " | " +
                    Percent(eb.detection_rate) + " |\n";
  }
  return t;
}

}  // namespace millimap::experiments
