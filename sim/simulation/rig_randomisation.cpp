#include "sim/simulation/rig_randomisation.h"

#include <Eigen/Geometry>

#include <cmath>
#include <sstream>

#include "sim/core/number_text.h"
#include "sim/core/random.h"

namespace millimap {
namespace {

constexpr uint64_t kRigStream = 5ull << 40;  // apart from the sensors' (simulation_internal.h)

double Uniform(Random& rng, const DrawRange& r) {
  return r.Fixed() ? r.lo : rng.Uniform(r.lo, r.hi);
}

std::vector<double> Draws(Random& rng, const DrawRange& r, int n) {
  std::vector<double> v;
  if (r.Fixed() && r.lo == 0) return v;
  for (int i = 0; i < n; ++i) v.push_back(Uniform(rng, r));
  return v;
}

std::string List(const std::vector<double>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + FormatNumber(v[i]);
  return s + "]";
}

}  // namespace

const std::vector<DrawRangeField>& RigRandomisationFields() {
  using R = RigRandomisationOptions;
  static const std::vector<DrawRangeField> fields = {
      {"radar_height_m", &R::radar_height_m, AtLeast(0, "m")},
      {"radar_pitch_deg", &R::radar_pitch_deg, Within("[]", -45, 45, "deg")},
      {"chain_gain_error_db", &R::chain_gain_error_db, AnyValue()},
      {"chain_phase_error_deg", &R::chain_phase_error_deg, AnyValue()},
      {"noise_figure_db", &R::noise_figure_db, AtLeast(0, "dB")},
      {"roughness_scale", &R::roughness_scale, Above(0)},
      {"diffuse_lobe_alpha", &R::diffuse_lobe_alpha, AtLeast(0)},
  };
  return fields;
}

bool RigRandomisationOptions::IsValid(std::string* error) const {
  for (const DrawRangeField& f : RigRandomisationFields()) {
    const DrawRange& r = this->*f.member;
    std::string what;
    if (!(std::isfinite(r.lo) && std::isfinite(r.hi) && r.lo <= r.hi)) {
      what = "expected [lo, hi] with lo <= hi";
    } else if (!f.rule.Holds(r.lo) || !f.rule.Holds(r.hi)) {
      what = "values " + f.rule.Text();
    }
    if (!what.empty()) {
      if (error) *error = f.key + ": " + what;
      return false;
    }
  }
  return true;
}

std::string RigDraw::ToYaml() const {
  std::ostringstream y;
  y << "# The rig and surfaces this run drew (sim/simulation/rig_randomisation.h)\n"
    << "seed: " << seed << "\n"
    << "radar_height_m: " << FormatNumber(radar_height_m) << "\n"
    << "radar_pitch_deg: " << FormatNumber(radar_pitch_deg) << "\n"
    << "tx_gain_error_db: " << List(tx_gain_error_db) << "\n"
    << "tx_phase_error_deg: " << List(tx_phase_error_deg) << "\n"
    << "rx_gain_error_db: " << List(rx_gain_error_db) << "\n"
    << "rx_phase_error_deg: " << List(rx_phase_error_deg) << "\n"
    << "noise_figure_db: " << FormatNumber(noise_figure_db) << "\n"
    << "roughness_scale: " << FormatNumber(roughness_scale) << "\n"
    << "diffuse_lobe_alpha: " << FormatNumber(diffuse_lobe_alpha) << "\n";
  return y.str();
}

RigDraw DrawRig(const RigRandomisationOptions& o, const SimulationOptions& simulation,
                uint64_t seed) {
  Random rng(seed, kRigStream);
  RigDraw d;
  d.seed = seed;
  d.radar_height_m = o.radar_height_m.Fixed() && o.radar_height_m.lo == 0
                         ? simulation.radar_extrinsic.translation().z()
                         : Uniform(rng, o.radar_height_m);
  d.radar_pitch_deg = Uniform(rng, o.radar_pitch_deg);
  const AntennaConfig& a = simulation.radar.antenna;
  d.tx_gain_error_db = Draws(rng, o.chain_gain_error_db, 3);
  d.tx_phase_error_deg = Draws(rng, o.chain_phase_error_deg, 3);
  d.rx_gain_error_db = Draws(rng, o.chain_gain_error_db, 4);
  d.rx_phase_error_deg = Draws(rng, o.chain_phase_error_deg, 4);
  if (d.tx_gain_error_db.empty()) d.tx_gain_error_db = a.tx_gain_error_db;
  if (d.tx_phase_error_deg.empty()) d.tx_phase_error_deg = a.tx_phase_error_deg;
  if (d.rx_gain_error_db.empty()) d.rx_gain_error_db = a.rx_gain_error_db;
  if (d.rx_phase_error_deg.empty()) d.rx_phase_error_deg = a.rx_phase_error_deg;
  d.noise_figure_db = o.noise_figure_db.Fixed() && o.noise_figure_db.lo == 0
                          ? simulation.radar.link.noise_figure_db
                          : Uniform(rng, o.noise_figure_db);
  d.roughness_scale = o.roughness_scale.Fixed()
                          ? o.roughness_scale.lo
                          : std::exp(rng.Uniform(std::log(o.roughness_scale.lo),
                                                 std::log(o.roughness_scale.hi)));
  d.diffuse_lobe_alpha = o.diffuse_lobe_alpha.Fixed() && o.diffuse_lobe_alpha.lo == 0
                             ? simulation.radar_simulator.tracer.diffuse_lobe_alpha
                             : Uniform(rng, o.diffuse_lobe_alpha);
  return d;
}

void ApplyRig(const RigDraw& d, SimulationOptions* s, ConstructionLibrary* library) {
  // The radar's new pose: its height, and pitched about its own y axis; the lidar keeps its
  // place relative to the radar.
  const Eigen::Isometry3d radar_before = s->radar_extrinsic.Isometry();
  Eigen::Isometry3d radar = radar_before;
  radar.translation().z() = d.radar_height_m;
  radar.linear() = radar_before.linear() *
                   Eigen::AngleAxisd(d.radar_pitch_deg * M_PI / 180.0, Eigen::Vector3d::UnitY())
                       .toRotationMatrix();
  s->lidar.mount = radar * radar_before.inverse() * s->lidar.mount;
  s->radar_extrinsic = SensorExtrinsic::FromIsometry(radar);
  AntennaConfig& a = s->radar.antenna;
  a.tx_gain_error_db = d.tx_gain_error_db;
  a.tx_phase_error_deg = d.tx_phase_error_deg;
  a.rx_gain_error_db = d.rx_gain_error_db;
  a.rx_phase_error_deg = d.rx_phase_error_deg;
  s->radar.link.noise_figure_db = d.noise_figure_db;
  s->radar_simulator.tracer.diffuse_lobe_alpha = d.diffuse_lobe_alpha;
  s->range_profiles.tracer.diffuse_lobe_alpha = d.diffuse_lobe_alpha;
  for (const std::string& name : library->Names()) {
    Construction c = *library->Find(name);
    c.roughness_rms_m *= d.roughness_scale;
    library->Add(c);
  }
}

}  // namespace millimap
