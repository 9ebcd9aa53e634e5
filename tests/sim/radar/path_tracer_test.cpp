#include "sim/radar/tracer/path_tracer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim/materials/construction_response.h"
#include "sim/scene/mesh/extrude.h"

namespace millimap {
namespace {

constexpr double kFrequency = 79e9;
constexpr double kLambda = 299792458.0 / kFrequency;

ConstructionLibrary TestLibrary() {
  ConstructionLibrary library;
  Construction plate{"smooth_metal", SemanticClass::kOther, {{"metal", 0.002}}, {}, 0.0};
  Construction rough{"rough_concrete", SemanticClass::kWall, {{"concrete", 0.2}}, {}, 0.001};
  Construction smooth{"smooth_concrete", SemanticClass::kWall, {{"concrete", 0.2}}, {}, 0.0};
  Construction stud{"stud_wall",
                    SemanticClass::kWall,
                    {{"plasterboard", 0.0125}, {"air", 0.075}, {"plasterboard", 0.0125}},
                    {},
                    0.0};
  for (const Construction& c : {plate, rough, smooth, stud}) library.Add(c);
  return library;
}

PathTracerOptions Options() {
  PathTracerOptions options;
  options.beam.spacing_deg = 1.0;
  return options;
}

// The strongest path with `bounces` reflections, or nullptr.
const RadarPath* Strongest(const std::vector<RadarPath>& paths, int bounces) {
  const RadarPath* best = nullptr;
  for (const RadarPath& p : paths) {
    if (p.bounces == bounces && (best == nullptr || std::abs(p.gain) > std::abs(best->gain)))
      best = &p;
  }
  return best;
}

// Paths of a radar at the origin looking along +x, moving at `velocity`, in `mesh` built of
// TestLibrary's constructions.
std::vector<RadarPath> TraceFromOrigin(const TriangleMesh& mesh, const PathTracerOptions& options,
                                       const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero()) {
  const auto scene = EmbreeScene::Create(mesh);
  const ConstructionLibrary library = TestLibrary();
  const RadarPathTracer tracer(*scene, library, kFrequency, options);
  return tracer.Trace(Eigen::Isometry3d::Identity(), velocity);
}

// TE coefficients of TestLibrary's construction `name` at incidence `theta`.
SlabCoefficients Coefficients(const std::string& name, double theta) {
  return ConstructionCoefficients(*TestLibrary().Find(name), kFrequency, theta, Polarization::kTE);
}

// A 4 m x 4 m smooth metal plate 3 m ahead.
TriangleMesh PlateMesh() {
  TriangleMesh mesh;
  AddBox({3, -2, -2}, {3.002f, 2, 2}, "smooth_metal", "plate", SemanticClass::kOther, &mesh);
  return mesh;
}

TEST(RadarPathTracer, FlatPlateAtNormalIncidenceFollowsTheImageMethod) {
  // A smooth metal plate 3 m ahead, 4 m x 4 m: the coherent echo has length 2R = 6 m and, by
  // the image method (Friis over 2R), |gain| = |Gamma| lambda / (4 pi 2R).
  PathTracerOptions options = Options();
  options.diffuse = false;
  const auto paths = TraceFromOrigin(PlateMesh(), options);
  const RadarPath* echo = Strongest(paths, 1);
  ASSERT_NE(echo, nullptr);
  const double gamma = std::abs(Coefficients("smooth_metal", 0.0).reflection);
  EXPECT_NEAR(echo->length_m, 6.0, 0.005);
  EXPECT_NEAR(std::abs(echo->gain), gamma * kLambda / (4 * M_PI * 6.0),
              1e-3 * kLambda / (4 * M_PI * 6.0));
  EXPECT_NEAR(echo->arrival.x(), 1.0, 1e-3);
  // Exactly one coherent single-bounce path survives the reception-sphere de-duplication.
  int single = 0;
  for (const RadarPath& p : paths) single += p.bounces == 1;
  EXPECT_EQ(single, 1);
}

TEST(RadarPathTracer, DopplerOfApproachingSensorIsTwoVOverLambda) {
  const auto paths = TraceFromOrigin(PlateMesh(), Options(), Eigen::Vector3d(0.5, 0, 0));
  const RadarPath* echo = Strongest(paths, 1);
  ASSERT_NE(echo, nullptr);
  EXPECT_NEAR(echo->doppler_hz, 2 * 0.5 / kLambda, 0.01 * 2 * 0.5 / kLambda);
}

TEST(RadarPathTracer, SmoothSurfacesScatterNoDiffusePowerRoughOnesDo) {
  // rho = 1 for zero roughness: every diffuse path has zero weight and is dropped.
  for (const char* name : {"smooth_concrete", "rough_concrete"}) {
    TriangleMesh mesh;
    AddBox({3, -2, -2}, {3.2f, 2, 2}, name, "wall", SemanticClass::kWall, &mesh);
    PathTracerOptions options = Options();
    options.specular = false;
    const auto paths = TraceFromOrigin(mesh, options);
    if (std::string(name) == "smooth_concrete") {
      EXPECT_TRUE(paths.empty());
    } else {
      EXPECT_GT(paths.size(), 100u);
    }
  }
}

TEST(RadarPathTracer, DiffusePowerMatchesTheLobeIntegral) {
  // For a large rough wall at distance R the diffuse paths sum, in power, to
  //   sum_rays lambda^2 |R|^2 (1 - rho^2) p(psi) dOmega / (4 pi d)^2.
  // With d ~ R/cos(delta) and psi = 2 delta for a ray at angle delta off the normal, the lobe
  // sampled over the wall integrates to int p(2 delta) cos^2(delta) dOmega: checked against a
  // direct numerical integral over the hemisphere (the wall spans +-80 degrees).
  const double R = 2.0;
  TriangleMesh mesh;
  AddBox({R, -12, -12}, {R + 0.2, 12, 12}, "rough_concrete", "wall", SemanticClass::kWall, &mesh);
  const auto scene = EmbreeScene::Create(mesh);
  const ConstructionLibrary library = TestLibrary();
  PathTracerOptions options = Options();
  options.specular = false;
  options.transmission = false;
  options.max_bounces = 1;
  options.beam.azimuth_span_deg = 160;
  options.beam.elevation_span_deg = 160;
  const RadarPathTracer tracer(*scene, library, kFrequency, options);
  const auto paths = tracer.Trace(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero());
  double total = 0;
  for (const RadarPath& p : paths) total += std::norm(p.gain);
  // Numerical integral with the same coefficients (normal incidence is not assumed: the
  // incidence angle and its |R|, rho vary with delta).
  const Construction& c = *library.Find("rough_concrete");
  double expected = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double az = (-80 + 160 * (i + 0.5) / n) * M_PI / 180;
      const double el = (-80 + 160 * (j + 0.5) / n) * M_PI / 180;
      const double d_el = 160.0 / n * M_PI / 180;
      const double d_omega = d_el * d_el * std::cos(el);
      const Eigen::Vector3d dir(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                std::sin(el));
      const double cos_i = dir.x();
      const double d = R / cos_i;
      const double theta = std::acos(cos_i);
      const auto te = ConstructionCoefficients(c, kFrequency, theta, Polarization::kTE).reflection;
      const auto tm = ConstructionCoefficients(c, kFrequency, theta, Polarization::kTM).reflection;
      const Eigen::Vector3d s = dir.cross(Eigen::Vector3d(-1, 0, 0));
      const double share =
          s.norm() < 1e-9 ? 1.0 : std::pow(Eigen::Vector3d(0, 0, 1).dot(s.normalized()), 2);
      const double r2 = std::norm(share * te + (1 - share) * tm);
      const double rho = RoughnessSpecularFactor(c.roughness_rms_m, kFrequency, theta);
      const double cos_psi = 2 * cos_i * cos_i - 1;  // psi = 2 delta
      const double lobe = (4 + 1) / (4 * M_PI) * std::pow(0.5 * (1 + cos_psi), 4);
      expected +=
          kLambda * kLambda * r2 * (1 - rho * rho) * lobe * d_omega / std::pow(4 * M_PI * d, 2);
    }
  }
  EXPECT_NEAR(total / expected, 1.0, 0.03);
}

TEST(RadarPathTracer, CorridorGivesMultibounceGhostsBehindTheWalls) {
  // A corridor 2 m wide along x, smooth walls at y = +-1, an end wall 8 m ahead, radar at the
  // centre looking 30 degrees toward the left wall. Paths with two or more reflections land, at
  // half their length along their arrival direction, beyond the surface they arrive from.
  TriangleMesh mesh;
  AddBox({-1, 1, -1}, {9, 1.2f, 2}, "smooth_concrete", "left", SemanticClass::kWall, &mesh);
  AddBox({-1, -1.2f, -1}, {9, -1, 2}, "smooth_concrete", "right", SemanticClass::kWall, &mesh);
  AddBox({8, -1.2f, -1}, {8.2f, 1.2f, 2}, "smooth_concrete", "end", SemanticClass::kWall, &mesh);
  const auto scene = EmbreeScene::Create(mesh);
  const ConstructionLibrary library = TestLibrary();
  const RadarPathTracer tracer(*scene, library, kFrequency, Options());
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(30 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto paths = tracer.Trace(pose, Eigen::Vector3d::Zero());
  int ghosts_behind = 0;
  for (const RadarPath& p : paths) {
    if (p.bounces < 2) continue;
    const Eigen::Vector3d apparent = pose * (0.5 * p.length_m * p.arrival);
    RayHit first =
        scene->Intersect({Eigen::Vector3f::Zero(), (pose.linear() * p.arrival).cast<float>()});
    ASSERT_TRUE(first.hit);
    EXPECT_GT(apparent.norm(), first.distance - 1e-3) << p.ToString();
    ghosts_behind += apparent.norm() > first.distance + 0.3;
  }
  EXPECT_GT(ghosts_behind, 0);
}

TEST(RadarPathTracer, TransmissionThroughStudWallReachesThePlateBehind) {
  // Stud wall at 2 m, metal plate at 4 m: the coherent echo of the plate crosses the stud wall
  // twice, so |gain| = |T|^2 |Gamma_metal| lambda / (4 pi L) with L ~ 8 m, T and Gamma at the
  // captured ray's incidence angle (within a degree of normal; the stud wall's resonant air gap
  // makes T vary by about 1 % per degree there).
  TriangleMesh mesh;
  AddBox({2, -3, -3}, {2.1f, 3, 3}, "stud_wall", "stud", SemanticClass::kWall, &mesh);
  AddBox({4, -3, -3}, {4.002f, 3, 3}, "smooth_metal", "plate", SemanticClass::kOther, &mesh);
  PathTracerOptions options = Options();
  options.diffuse = false;
  const auto paths = TraceFromOrigin(mesh, options);
  int found = 0;
  for (const RadarPath& p : paths) {
    if (p.bounces != 1 || std::abs(p.length_m - 8.0) > 0.01) continue;
    ++found;
    const double theta = std::acos(p.arrival.x());
    EXPECT_LT(theta, 1.0 * M_PI / 180);
    const double t = std::abs(Coefficients("stud_wall", theta).transmission);
    const double g = std::abs(Coefficients("smooth_metal", theta).reflection);
    EXPECT_NEAR(std::abs(p.gain) / (t * t * g * kLambda / (4 * M_PI * p.length_m)), 1.0, 2e-3);
    EXPECT_EQ(p.last_class, SemanticClass::kOther);
  }
  EXPECT_EQ(found, 1);
}

TEST(RadarPathTracer, DiffuseTargetBehindAGlassPaneComesBackThroughIt) {
  // A rough concrete wall 4 m ahead, seen through a 6 mm glass pane at 2 m (a 4 m x 4 m sheet
  // for the diffuse returns of the wall, which reach the sensor only through it). A diffuse
  // return of the wall leaves along the launch ray and comes back along the same line, so it
  // crosses the pane twice at one angle theta and one share te of the (vertical) field across
  // the plane of incidence, so its power is |T|^4 of the same return without the pane, with
  // T = te T_TE(theta) + (1 - te) T_TM(theta): |T|^2 each way.
  ConstructionLibrary library = TestLibrary();
  library.Add({"glass_6mm", SemanticClass::kGlass, {{"glass", 0.006}}, {}, 0.0});
  const Construction& glass = *library.Find("glass_6mm");
  TriangleMesh wall, behind_pane;
  AddBox({4, -3, -3}, {4.2f, 3, 3}, "rough_concrete", "wall", SemanticClass::kWall, &wall);
  behind_pane = wall;
  AddBox({2, -2, -2}, {2.006f, 2, 2}, "glass_6mm", "pane", SemanticClass::kGlass, &behind_pane);
  PathTracerOptions options = Options();
  options.specular = false;
  auto diffuse_of_wall = [&](const TriangleMesh& mesh) {
    const auto scene = EmbreeScene::Create(mesh);
    const RadarPathTracer tracer(*scene, library, kFrequency, options);
    std::vector<RadarPath> out;
    for (const RadarPath& p :
         tracer.Trace(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero())) {
      // Single-bounce returns of the wall whose line crosses the pane well inside its edges.
      const Eigen::Vector3d& d = p.departure;
      if (p.bounces == 1 && p.last_class == SemanticClass::kWall && std::abs(d.y() / d.x()) < 0.9 &&
          std::abs(d.z() / d.x()) < 0.9) {
        out.push_back(p);
      }
    }
    return out;
  };
  const std::vector<RadarPath> free = diffuse_of_wall(wall);
  const std::vector<RadarPath> through = diffuse_of_wall(behind_pane);
  ASSERT_GT(through.size(), 100u);  // none came back before shadow rays crossed thin panes
  size_t compared = 0;
  for (const RadarPath& p : through) {
    for (const RadarPath& q : free) {
      if ((p.departure - q.departure).norm() > 1e-9) continue;  // its twin without the pane
      const double theta = std::acos(std::abs(p.departure.x()));
      const Eigen::Vector3d s = p.departure.cross(Eigen::Vector3d::UnitX());
      const double te = s.squaredNorm() < 1e-18 ? 1.0 : s.z() * s.z() / s.squaredNorm();
      const std::complex<double> t =
          te * ConstructionCoefficients(glass, kFrequency, theta, Polarization::kTE).transmission +
          (1 - te) *
              ConstructionCoefficients(glass, kFrequency, theta, Polarization::kTM).transmission;
      const double expected = std::norm(t) * std::norm(t);
      EXPECT_NEAR(std::norm(p.gain) / std::norm(q.gain), expected, 0.01 * expected)
          << "theta " << theta * 180 / M_PI << " deg, te " << te;
      ++compared;
    }
  }
  EXPECT_GT(compared, 100u);
}

TEST(RadarPathTracer, SlabStepGivesTheSamePathsAsFindingTheFarFace) {
  // A 4 m x 4 m room of stud walls (TestLibrary's, 0.1 m thick), as prisms whose inner and outer
  // faces are marked 0.1 m apart (footprint edges 0 and 2), inside a smooth concrete shell 1 m
  // beyond. A ray through a marked face resumes beyond the opposite face in one query; without
  // the marks a second query finds that face. The paths must be the same, with fewer rays.
  TriangleMesh stepped;
  TriangleTag tag;
  tag.construction = stepped.ConstructionIndex("stud_wall");
  tag.element = stepped.AddElement("stud");
  tag.semantic_class = SemanticClass::kWall;
  const PrismSlabFaces faces{PrismSlabFaces::Kind::kSideEdges02, 0.1f};
  AddPrism({{2.1, -2}, {2.1, 2}, {2.0, 2}, {2.0, -2}}, -1, 2, tag, &stepped, faces);
  AddPrism({{-2.0, -2}, {-2.0, 2}, {-2.1, 2}, {-2.1, -2}}, -1, 2, tag, &stepped, faces);
  AddPrism({{-2, 2.0}, {2, 2.0}, {2, 2.1}, {-2, 2.1}}, -1, 2, tag, &stepped, faces);
  AddPrism({{-2, -2.1}, {2, -2.1}, {2, -2.0}, {-2, -2.0}}, -1, 2, tag, &stepped, faces);
  AddBox({3, -3, -1}, {3.2f, 3, 2}, "smooth_concrete", "east", SemanticClass::kWall, &stepped);
  AddBox({-3.2f, -3, -1}, {-3, 3, 2}, "smooth_concrete", "west", SemanticClass::kWall, &stepped);
  AddBox({-3, 3, -1}, {3, 3.2f, 2}, "smooth_concrete", "north", SemanticClass::kWall, &stepped);
  AddBox({-3, -3.2f, -1}, {3, -3, 2}, "smooth_concrete", "south", SemanticClass::kWall, &stepped);
  TriangleMesh searched = stepped;
  size_t marked = 0;
  for (TriangleTag& t : searched.tags) {
    marked += t.slab_thickness > 0;
    t.slab_thickness = 0;
  }
  ASSERT_EQ(marked, 16u);
  const ConstructionLibrary library = TestLibrary();
  auto trace = [&](const TriangleMesh& mesh, PathTracerStats* stats) {
    const auto scene = EmbreeScene::Create(mesh);
    const RadarPathTracer tracer(*scene, library, kFrequency, Options());
    return tracer.Trace(Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero(), stats);
  };
  PathTracerStats with_step, without;
  const std::vector<RadarPath> a = trace(stepped, &with_step);
  const std::vector<RadarPath> b = trace(searched, &without);
  EXPECT_LT(with_step.rays_intersected, without.rays_intersected);
  ASSERT_EQ(a.size(), b.size());
  // A ray through a wall reaches what lies beyond one query later without the step, so the paths
  // come out in another order: each path of one trace has its twin in the other (the same launch,
  // bounces and last element), the same to the float precision of Embree's hit distances.
  std::vector<uint8_t> used(b.size(), 0);
  size_t through_stud = 0;  // paths whose last reflection is off the concrete shell
  for (const RadarPath& p : a) {
    size_t twin = b.size();
    for (size_t j = 0; j < b.size(); ++j) {
      if (!used[j] && b[j].bounces == p.bounces && b[j].last_element == p.last_element &&
          (b[j].departure - p.departure).norm() < 1e-9 &&
          (b[j].arrival - p.arrival).norm() < 1e-4 && std::abs(b[j].length_m - p.length_m) < 1e-5) {
        twin = j;
        break;
      }
    }
    ASSERT_LT(twin, b.size()) << "no twin for " << p.ToString();
    used[twin] = 1;
    EXPECT_NEAR(std::abs(p.gain - b[twin].gain), 0.0, 1e-4 * std::abs(b[twin].gain));
    through_stud += p.last_element != 0;
  }
  EXPECT_GT(through_stud, 0u);
}

}  // namespace
}  // namespace millimap

namespace millimap {
namespace {

// Shadow rays that any hit would stop go to rtcOccluded: those with no interaction left, and
// those whose return even the most transparent construction would push below the floor. Two stud
// walls before a concrete shell; with no floor (interactions only) and with floors at which some
// returns come back through the studs (1e-17: a bound 1000 times too loose loses some), the paths
// are bit for bit those of closest-hit shadow rays, with some queries moved to occlusion.
TEST(RadarPathTracer, OcclusionQueriesGiveTheSamePathsAsClosestHits) {
  TriangleMesh mesh;
  AddBox({2.0, -2, -1}, {2.1f, 2, 2}, "stud_wall", "east_stud", SemanticClass::kWall, &mesh);
  AddBox({-1, 1.0, -1}, {2.0, 1.1f, 2}, "stud_wall", "north_stud", SemanticClass::kWall, &mesh);
  AddBox({3, -3, -1}, {3.2f, 3, 2}, "rough_concrete", "east", SemanticClass::kWall, &mesh);
  AddBox({-3, 3, -1}, {3, 3.2f, 2}, "rough_concrete", "north", SemanticClass::kWall, &mesh);
  AddBox({-3, -3.2f, -1}, {3, -3, 2}, "rough_concrete", "south", SemanticClass::kWall, &mesh);
  const auto scene = EmbreeScene::Create(mesh);
  const ConstructionLibrary library = TestLibrary();
  for (const double floor : {0.0, 1e-15, 1e-17}) {
    PathTracerOptions options = Options();
    options.max_interactions = 3;
    options.min_return_gain2 = floor;
    PathTracerStats with_stats, without_stats;
    const RadarPathTracer with(*scene, library, kFrequency, options);
    options.occlusion_queries = false;
    const RadarPathTracer without(*scene, library, kFrequency, options);
    const Eigen::Isometry3d pose(Eigen::Translation3d(0.5, 0, 0.5));
    const auto a = with.Trace(pose, Eigen::Vector3d::Zero(), &with_stats);
    const auto b = without.Trace(pose, Eigen::Vector3d::Zero(), &without_stats);
    ASSERT_EQ(a.size(), b.size()) << "floor " << floor;
    for (size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].gain, b[i].gain) << i;
      EXPECT_EQ(a[i].length_m, b[i].length_m) << i;
    }
    EXPECT_GT(with_stats.rays_occluded, 0u) << "floor " << floor;
    EXPECT_EQ(without_stats.rays_occluded, 0u);
    EXPECT_EQ(with_stats.rays_occluded + with_stats.rays_intersected,
              without_stats.rays_intersected);
    EXPECT_EQ(with_stats.shadow_rays, without_stats.shadow_rays);
  }
}

}  // namespace
}  // namespace millimap
