#include "models/features/classification_report.h"

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace millimap {

ClassificationReport MakeReport(const std::vector<int>& truth, const std::vector<int>& predicted,
                                const std::vector<std::string>& class_names) {
  if (truth.size() != predicted.size()) {
    throw std::invalid_argument("MakeReport: truth and predictions differ in size");
  }
  const int k = static_cast<int>(class_names.size());
  ClassificationReport r;
  r.class_names = class_names;
  r.confusion.assign(static_cast<size_t>(k), std::vector<long>(static_cast<size_t>(k) + 1, 0));
  long correct = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    const int t = truth[i], p = predicted[i];
    if (t < 0 || t >= k || p < kUnknownLabel || p >= k) {
      throw std::invalid_argument("MakeReport: label out of range");
    }
    ++r.confusion[static_cast<size_t>(t)][static_cast<size_t>(p < 0 ? k : p)];
    correct += t == p ? 1 : 0;
    r.unknown += p < 0 ? 1 : 0;
  }
  r.samples = static_cast<long>(truth.size());
  r.accuracy = r.samples > 0 ? static_cast<double>(correct) / r.samples : 0;
  int present = 0;
  for (int c = 0; c < k; ++c) {
    long predicted_c = 0, actual_c = 0;
    for (int t = 0; t < k; ++t) predicted_c += r.confusion[t][c];
    for (int p = 0; p <= k; ++p) actual_c += r.confusion[c][p];
    const double tp = static_cast<double>(r.confusion[c][c]);
    const double precision = predicted_c > 0 ? tp / predicted_c : 0;
    const double recall = actual_c > 0 ? tp / actual_c : 0;
    r.precision.push_back(precision);
    r.recall.push_back(recall);
    r.f1.push_back(precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0);
    if (actual_c > 0) {
      r.macro_f1 += r.f1.back();
      ++present;
    }
  }
  if (present > 0) r.macro_f1 /= present;
  return r;
}

Json ClassificationReport::ToJson() const {
  Json j;
  j["samples"] = samples;
  j["accuracy"] = accuracy;
  j["macro_f1"] = macro_f1;
  j["unknown"] = unknown;
  Json classes = Json::array();
  for (size_t c = 0; c < class_names.size(); ++c) {
    classes.push_back({{"class", class_names[c]},
                       {"precision", precision[c]},
                       {"recall", recall[c]},
                       {"f1", f1[c]}});
  }
  j["classes"] = classes;
  Json labels = Json::array();
  for (const std::string& name : class_names) labels.push_back(name);
  labels.push_back("unknown");
  j["confusion_columns"] = labels;
  j["confusion"] = confusion;  // rows: truth in class order
  return j;
}

std::string ClassificationReport::ToText() const {
  std::ostringstream s;
  char line[160];
  std::snprintf(line, sizeof line, "samples %ld  accuracy %.3f  macro-F1 %.3f  unknown %ld\n",
                samples, accuracy, macro_f1, unknown);
  s << line;
  s << "class      precision  recall     F1\n";
  for (size_t c = 0; c < class_names.size(); ++c) {
    std::snprintf(line, sizeof line, "%-10s %9.3f %7.3f %6.3f\n", class_names[c].c_str(),
                  precision[c], recall[c], f1[c]);
    s << line;
  }
  s << "confusion (rows truth, columns predicted):\n          ";
  for (const std::string& name : class_names) {
    std::snprintf(line, sizeof line, " %7s", name.c_str());
    s << line;
  }
  s << " unknown\n";
  for (size_t t = 0; t < class_names.size(); ++t) {
    std::snprintf(line, sizeof line, "%-10s", class_names[t].c_str());
    s << line;
    for (long n : confusion[t]) {
      std::snprintf(line, sizeof line, " %7ld", n);
      s << line;
    }
    s << "\n";
  }
  return s.str();
}

}  // namespace millimap
