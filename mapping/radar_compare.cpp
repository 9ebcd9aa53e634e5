#include "mapping/radar_compare.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mapping/radar_run_stats.h"
#include "sim/core/error.h"
#include "sim/core/json.h"
#include "sim/core/number_text.h"

namespace millimap::mapping {
namespace {

bool HasField(const StreamInfo& stream, const std::string& name) {
  for (const FieldSpec& f : stream.fields) {
    if (f.name == name) return true;
  }
  return false;
}

// The per-frame and per-point samples of one run.
struct RunSamples {
  std::vector<double> points_per_frame, range, azimuth, snr, velocity;
};

RunSamples Collect(const RecordingReader& run, const RadarCompareOptions& options) {
  RequireInput(run.header().radar.present && run.num_radar_frames() > 0, run.directory(),
               "run has no radar frames to compare");
  RunSamples s;
  for (size_t i = 0; i < run.num_radar_frames(); ++i) {
    const RadarFrame frame = run.ReadRadar(i);
    size_t kept = 0;
    for (const RadarPoint& p : frame.points) {
      const double range = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
      if (range > options.max_range_m) continue;
      ++kept;
      s.range.push_back(range);
      s.azimuth.push_back(std::abs(std::atan2(p.y, p.x)) * 180.0 / M_PI);
      s.snr.push_back(p.snr_db);
      s.velocity.push_back(p.velocity);
    }
    s.points_per_frame.push_back(static_cast<double>(kept));
  }
  return s;
}

RadarQuantityComparison Compare(const char* name, const char* unit, std::vector<double> sim,
                                std::vector<double> real) {
  RadarQuantityComparison q;
  q.name = name;
  q.unit = unit;
  q.compared = true;
  q.ks_distance = KolmogorovSmirnovDistance(sim, real);
  q.sim_median = Percentile(sim, 50);
  q.real_median = Percentile(real, 50);
  q.sim = std::move(sim);
  q.real = std::move(real);
  return q;
}

RadarQuantityComparison Missing(const char* name, const char* unit, const std::string& why) {
  RadarQuantityComparison q;
  q.name = name;
  q.unit = unit;
  q.missing = why;
  return q;
}

}  // namespace

bool RadarCompareOptions::IsValid(std::string* error) const {
  if (!(max_range_m > 0)) {
    if (error) *error = "key 'max_range_m': expected a range > 0 m";
    return false;
  }
  return true;
}

double KolmogorovSmirnovDistance(std::vector<double> a, std::vector<double> b) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  size_t i = 0, j = 0;
  double d = 0;
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] <= x) ++i;  // step past ties on both sides together
    while (j < b.size() && b[j] <= x) ++j;
    const double fa = static_cast<double>(i) / a.size(), fb = static_cast<double>(j) / b.size();
    d = std::max(d, std::abs(fa - fb));
  }
  return d;
}

RadarComparison CompareRadarRuns(const RecordingReader& sim, const RecordingReader& real,
                                 const RadarCompareOptions& options) {
  std::string error;
  RequireInput(options.IsValid(&error), "--max-range", error);
  RunSamples s = Collect(sim, options), r = Collect(real, options);
  RadarComparison c;
  c.sim_run = sim.directory();
  c.real_run = real.directory();
  c.sim_frames = sim.num_radar_frames();
  c.real_frames = real.num_radar_frames();
  c.quantities.push_back(Compare("points_per_frame", "1", s.points_per_frame, r.points_per_frame));
  c.quantities.push_back(Compare("range_m", "m", s.range, r.range));
  c.quantities.push_back(Compare("abs_azimuth_deg", "deg", s.azimuth, r.azimuth));
  auto field = [&](const char* field, const char* name, const char* unit,
                   std::vector<double>& sim_values, std::vector<double>& real_values) {
    const bool in_sim = HasField(sim.header().radar, field);
    const bool in_real = HasField(real.header().radar, field);
    if (in_sim && in_real) return Compare(name, unit, sim_values, real_values);
    return Missing(name, unit, std::string("no '") + field + "' field in the " +
                                   (in_sim ? "real" : in_real ? "simulated" : "two") + " run" +
                                   (in_sim || in_real ? "" : "s"));
  };
  c.quantities.push_back(field("snr_db", "snr_db", "dB", s.snr, r.snr));
  c.quantities.push_back(field("velocity", "radial_velocity_mps", "m/s", s.velocity, r.velocity));
  return c;
}

std::string RadarComparison::ToString() const {
  std::ostringstream out;
  out << "radar compare: " << sim_run << " (simulated, " << sim_frames << " frames) vs "
      << real_run << " (real, " << real_frames << " frames)\n";
  for (const RadarQuantityComparison& q : quantities) {
    out << "  " << q.name << ": ";
    if (!q.compared) {
      out << "not compared (" << q.missing << ")\n";
      continue;
    }
    auto rounded = [](double v) { return FormatNumber(std::round(v * 1000) / 1000); };
    out << "KS " << rounded(q.ks_distance) << ", median " << rounded(q.sim_median) << " vs "
        << rounded(q.real_median) << (q.unit == "1" ? "" : " " + q.unit) << " (" << q.sim.size()
        << " vs " << q.real.size() << " samples)\n";
  }
  return out.str();
}

std::string RadarComparison::ToJson() const {
  Json j;
  j["sim_run"] = sim_run;
  j["real_run"] = real_run;
  j["sim_frames"] = sim_frames;
  j["real_frames"] = real_frames;
  Json list = Json::object();
  for (const RadarQuantityComparison& q : quantities) {
    Json e;
    e["unit"] = q.unit;
    e["compared"] = q.compared;
    if (!q.compared) e["missing"] = q.missing;
    e["ks_distance"] = q.ks_distance;
    e["sim_median"] = q.sim_median;
    e["real_median"] = q.real_median;
    e["sim_samples"] = q.sim.size();
    e["real_samples"] = q.real.size();
    list[q.name] = e;
  }
  j["quantities"] = list;
  return JsonLine(j);
}

}  // namespace millimap::mapping
