#include "sim/trajectory/survey_targets.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <utility>

#include "sim/core/error.h"
#include "sim/core/random.h"
#include "sim/trajectory/clearance_map.h"
#include "sim/trajectory/grid_planner.h"

namespace millimap {
namespace {

constexpr double kMaxVerticalNz = 0.1;          // |n_z| below this: a vertical face
constexpr double kSameNormalCos = 0.99996;      // cos(0.5 deg): same face orientation
constexpr double kSamePlaneM = 0.002;           // plane offsets within 2 mm: same face
constexpr double kMergeGapM = 0.001;            // cut segments closer than 1 mm join
constexpr double kHitToleranceM = 0.02;         // the probe ray must hit within 2 cm
constexpr int kJitterSamples = 9;               // stops checked across +-4 sigma of jitter
constexpr uint64_t kCapStream = 0x5a7e0000;     // + class value

// A planar vertical face of one element: plane {p : normal . p = offset} (2-D), tangent
// t = normal rotated +90 deg, and the [s0, s1] ranges (along t) of its triangles' cuts at the
// probe height.
struct Face {
  uint32_t element = 0;
  SemanticClass label = SemanticClass::kOther;
  std::string construction;
  Eigen::Vector2d normal{1, 0};
  double offset = 0;
  std::vector<std::pair<double, double>> cuts;
  Eigen::Vector2d tangent() const { return {-normal.y(), normal.x()}; }
};

// The cut of triangle abc by the plane z = h as a segment; false when it does not cross.
bool CutAtHeight(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                 double h, Eigen::Vector2d* p, Eigen::Vector2d* q) {
  std::vector<Eigen::Vector2d> points;
  const Eigen::Vector3d v[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d& u = v[i];
    const Eigen::Vector3d& w = v[(i + 1) % 3];
    if (u.z() == w.z() || h < std::min(u.z(), w.z()) || h > std::max(u.z(), w.z())) continue;
    const double t = (h - u.z()) / (w.z() - u.z());
    points.push_back((u + t * (w - u)).head<2>());
  }
  if (points.size() < 2) return false;
  *p = points.front();
  *q = points.back();
  return true;
}

// Step 1: the faces of the wanted classes with their cuts at height h.
std::vector<Face> CollectFaces(const TriangleMesh& mesh, const SurveyTargetOptions& options,
                               double h) {
  std::vector<Face> faces;
  std::map<uint32_t, std::vector<size_t>> faces_of_element;
  for (size_t i = 0; i < mesh.num_triangles(); ++i) {
    const TriangleTag& tag = mesh.tags[i];
    if (std::find(options.classes.begin(), options.classes.end(), tag.semantic_class) ==
        options.classes.end()) {
      continue;
    }
    const Eigen::Vector3i& tri = mesh.triangles[i];
    const Eigen::Vector3d a = mesh.vertices[tri[0]].cast<double>();
    const Eigen::Vector3d b = mesh.vertices[tri[1]].cast<double>();
    const Eigen::Vector3d c = mesh.vertices[tri[2]].cast<double>();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-12 || std::abs(n.z()) >= kMaxVerticalNz * n.norm()) continue;
    Eigen::Vector2d p, q;
    if (!CutAtHeight(a, b, c, h, &p, &q)) continue;
    const Eigen::Vector2d normal = n.head<2>().normalized();
    const double offset = normal.dot(a.head<2>());
    Face* face = nullptr;
    for (size_t k : faces_of_element[tag.element]) {
      if (faces[k].normal.dot(normal) > kSameNormalCos &&
          std::abs(faces[k].offset - offset) < kSamePlaneM) {
        face = &faces[k];
        break;
      }
    }
    if (face == nullptr) {
      faces_of_element[tag.element].push_back(faces.size());
      faces.push_back({tag.element,
                       tag.semantic_class,
                       mesh.construction_names[tag.construction],
                       normal,
                       offset,
                       {}});
      face = &faces.back();
    }
    const double s0 = face->tangent().dot(p), s1 = face->tangent().dot(q);
    if (std::abs(s1 - s0) > 1e-6) face->cuts.emplace_back(std::min(s0, s1), std::max(s0, s1));
  }
  return faces;
}

// Step 2: candidate points of one face.
void AddCandidates(const Face& face, const SurveyTargetOptions& options, double h,
                   std::vector<SurveyTarget>* out, std::vector<uint32_t>* elements) {
  std::vector<std::pair<double, double>> cuts = face.cuts;
  std::sort(cuts.begin(), cuts.end());
  std::vector<std::pair<double, double>> strips;
  for (const auto& cut : cuts) {
    if (!strips.empty() && cut.first <= strips.back().second + kMergeGapM) {
      strips.back().second = std::max(strips.back().second, cut.second);
    } else {
      strips.push_back(cut);
    }
  }
  for (const auto& [s0, s1] : strips) {
    const double width = s1 - s0;
    if (width < options.min_face_width_m) continue;
    const int n = std::max(1, static_cast<int>(std::lround(width / options.spacing_m)));
    for (int k = 0; k < n; ++k) {
      const double s = s0 + (k + 0.5) * width / n;
      const Eigen::Vector2d p = face.offset * face.normal + s * face.tangent();
      out->push_back({{p.x(), p.y(), h},
                      {face.normal.x(), face.normal.y(), 0},
                      face.label,
                      face.construction});
      elements->push_back(face.element);
    }
  }
}

// Check (a): nothing between the stop and the target, and the target's element is hit.
bool Visible(const EmbreeScene& scene, const SurveyTarget& target, uint32_t element,
             double standoff) {
  Ray ray;
  ray.origin = (target.point + standoff * target.normal).cast<float>();
  ray.direction = (-target.normal).cast<float>();
  ray.t_far = static_cast<float>(standoff + 0.1);
  const RayHit hit = scene.Intersect(ray);
  return hit.hit && hit.element == element &&
         std::abs(hit.distance - standoff) < kHitToleranceM &&
         hit.normal.cast<double>().dot(target.normal) > 0.9;
}

// The planning cell PlanSurvey stops in for a stop `distance` in front of the target (snapped
// as it snaps), or -1.
int StopCell(const GridPlanner& planner, const SurveyTarget& target, double distance,
             double snap_radius) {
  const Eigen::Vector2d stop =
      target.point.head<2>() + std::max(0.05, distance) * target.normal.head<2>();
  const int cell = planner.CellOf(stop);
  return planner.Traversable(cell) ? cell : planner.NearestTraversable(stop, snap_radius);
}

// Step 5: greedy nearest-first order from `start_cell`.
std::vector<size_t> NearestFirstOrder(const GridPlanner& planner, int start_cell,
                                      const std::vector<int>& stop_cells) {
  std::multimap<int, size_t> remaining;  // stop cell -> target, lowest index first
  for (size_t i = 0; i < stop_cells.size(); ++i) remaining.emplace(stop_cells[i], i);
  std::vector<size_t> order;
  int current = start_cell;
  while (!remaining.empty()) {
    const std::vector<int> path = planner.PathToNearest(
        current, [&](int cell) { return remaining.count(cell) > 0; });
    if (path.empty()) break;  // not expected: every stop is reachable from the start
    current = path.back();
    auto [first, last] = remaining.equal_range(current);
    for (auto it = first; it != last; ++it) order.push_back(it->second);
    remaining.erase(first, last);
  }
  std::vector<size_t> rest;
  for (const auto& entry : remaining) rest.push_back(entry.second);
  std::sort(rest.begin(), rest.end());
  order.insert(order.end(), rest.begin(), rest.end());
  return order;
}

}  // namespace

const FieldTable<SurveyTargetOptions>& SurveyTargetFields() {
  using T = SurveyTargetOptions;
  static const FieldTable<SurveyTargetOptions> table = {
      Field("spacing_m", &T::spacing_m, Above(0, "m"),
            "one stop per this much face width at the radar's height, m"),
      Field("min_face_width_m", &T::min_face_width_m, AtLeast(0, "m"),
            "narrower faces (wall ends, reveals) get no stop, m"),
      Field("max_per_class", &T::max_per_class, AtLeast(0, "(0: no cap)"),
            "at most this many stops of one class (seeded subset); 0: all"),
  };
  return table;
}

bool SurveyTargetOptions::IsValid(std::string* error) const {
  if (classes.empty()) {
    if (error != nullptr) *error = "classes: expected at least one class";
    return false;
  }
  return CheckFields(SurveyTargetFields(), *this, error);
}

std::string SurveyTargetSet::ToString() const {
  std::ostringstream s;
  s << targets.size() << " survey targets (";
  for (int c = 0; c < kNumSemanticClasses; ++c) {
    s << (c > 0 ? ", " : "") << millimap::ToString(static_cast<SemanticClass>(c)) << " "
      << per_class[c];
  }
  s << ") of " << candidates << " candidates: " << occluded << " occluded, " << unreachable
    << " unreachable, " << capped << " capped; start " << start.ToString();
  return s.str();
}

SurveyTargetSet SelectSurveyTargets(const EmbreeScene& scene, const RosMap& map,
                                    const SurveyOptions& survey,
                                    const SurveyTargetOptions& options, double sensor_height_m,
                                    uint64_t seed) {
  std::string error;
  if (!options.IsValid(&error)) ThrowInputError("survey targets", error);
  if (!survey.IsValid(&error)) ThrowInputError("survey", error);
  const ClearanceMap clearance(map);
  const GridPlanner planner(clearance, survey.route.planner);
  const int start_cell = ChooseStartCell(planner, survey.route.start, survey.route.start_near);
  SurveyTargetSet set;
  if (survey.route.start) {
    set.start = *survey.route.start;
  } else {
    const Eigen::Vector2d c = planner.Centre(start_cell);
    set.start = Pose2D{c.x(), c.y(), 0};
  }
  std::vector<char> reachable(static_cast<size_t>(planner.num_cells()), 0);
  for (int cell : planner.Reachable(start_cell)) reachable[static_cast<size_t>(cell)] = 1;

  std::vector<SurveyTarget> candidates;
  std::vector<uint32_t> elements;
  for (const Face& face : CollectFaces(scene.mesh(), options, sensor_height_m)) {
    AddCandidates(face, options, sensor_height_m, &candidates, &elements);
  }
  set.candidates = candidates.size();

  // Checks (a) and (b); kept candidates by class, in mesh order.
  std::array<std::vector<size_t>, kNumSemanticClasses> kept;
  std::vector<int> stop_cell(candidates.size(), -1);
  for (size_t i = 0; i < candidates.size(); ++i) {
    const SurveyTarget& target = candidates[i];
    if (!Visible(scene, target, elements[i], survey.standoff_m)) {
      ++set.occluded;
      continue;
    }
    const int nominal = planner.CellOf(target.point.head<2>() +
                                       survey.standoff_m * target.normal.head<2>());
    bool ok = planner.Traversable(nominal) && reachable[static_cast<size_t>(nominal)];
    for (int k = 0; ok && k < kJitterSamples; ++k) {
      const double sigmas = -4.0 + 8.0 * k / (kJitterSamples - 1);
      const double distance = survey.standoff_m + sigmas * survey.standoff_jitter_m;
      const int cell = StopCell(planner, target, distance, survey.snap_radius_m);
      ok = cell >= 0 && reachable[static_cast<size_t>(cell)];
    }
    if (!ok) {
      ++set.unreachable;
      continue;
    }
    stop_cell[i] = nominal;
    kept[static_cast<size_t>(target.label)].push_back(i);
  }

  // Step 4: a seeded subset per class (partial Fisher-Yates), back in mesh order.
  std::vector<size_t> chosen;
  for (int c = 0; c < kNumSemanticClasses; ++c) {
    std::vector<size_t>& ids = kept[static_cast<size_t>(c)];
    const size_t cap = static_cast<size_t>(options.max_per_class);
    if (cap > 0 && ids.size() > cap) {
      Random random(seed, kCapStream + static_cast<uint64_t>(c));
      for (size_t k = 0; k < cap; ++k) {
        const int pick = random.UniformInt(static_cast<int>(k), static_cast<int>(ids.size()) - 1);
        std::swap(ids[k], ids[static_cast<size_t>(pick)]);
      }
      set.capped += ids.size() - cap;
      ids.resize(cap);
      std::sort(ids.begin(), ids.end());
    }
    set.per_class[static_cast<size_t>(c)] = ids.size();
    chosen.insert(chosen.end(), ids.begin(), ids.end());
  }
  std::sort(chosen.begin(), chosen.end());

  std::vector<int> cells;
  for (size_t i : chosen) cells.push_back(stop_cell[i]);
  for (size_t k : NearestFirstOrder(planner, start_cell, cells)) {
    set.targets.push_back(candidates[chosen[k]]);
  }
  return set;
}

}  // namespace millimap
