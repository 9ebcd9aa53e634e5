#include "sim/radar/radar_bench.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "sim/core/error.h"
#include "sim/core/json.h"
#include "sim/core/thread_cpu_time.h"
#include "sim/scene/embree/embree_scene.h"
#include "sim/scene/generator/building_generator.h"
#include "sim/scene/mesh/extrude.h"

namespace millimap {

bool RadarBenchOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (!radar.IsValid(error)) return false;
  if (!simulator.IsValid(error)) return false;
  if (frames < 1) return fail("frames: expected >= 1");
  if (tiles < 1 || tiles > 4) return fail("tiles: expected 1 to 4");
  if (!(height_m > 0)) return fail("height_m: expected > 0");
  return true;
}

TriangleMesh RadarBenchScene(const RadarBenchOptions& options, const ConstructionLibrary& library,
                             int count, std::vector<Eigen::Isometry3d>* poses, double* area_m2) {
  GeneratorOptions generator;
  generator.style = BuildingStyle::kOffice;
  generator.floors = options.tiles;
  generator.seed = options.building_seed;
  const std::vector<GeneratedFloor> floors = GenerateBuildingFloors(generator);
  TriangleMesh scene;
  std::vector<CmRect> corridors;  // in the scene frame, cm
  std::vector<Eigen::Vector2d> offsets;
  double area = 0;
  for (size_t i = 0; i < floors.size(); ++i) {
    const CmRect& interior = floors[i].layout.interior;
    // 2 x 2 grid; 1 m between the outer walls' centre lines and the next tile.
    const int dx = (i % 2 == 1) ? interior.Width() + 100 : 0;
    const int dy = (i >= 2) ? interior.Height() + 100 : 0;
    TriangleMesh mesh = ExtrudeFloorPlan(floors[i].plan, library);
    const Eigen::Vector3f shift(Metres(dx), Metres(dy), 0);
    for (Eigen::Vector3f& v : mesh.vertices) v += shift;
    scene.Append(mesh);
    area += floors[i].layout.SpaceAreaM2();
    for (const Space& space : floors[i].layout.spaces) {
      if (space.kind != SpaceKind::kCorridor) continue;
      CmRect r = space.rect;
      r.x0 += dx, r.x1 += dx, r.y0 += dy, r.y1 += dy;
      corridors.push_back(r);
    }
  }
  if (area_m2 != nullptr) *area_m2 = area;
  if (poses != nullptr) {
    RequireInput(!corridors.empty(), "radar bench", "the generated office has no corridors");
    poses->clear();
    const int per_corridor = (count + static_cast<int>(corridors.size()) - 1) /
                             static_cast<int>(corridors.size());
    for (int i = 0; i < count; ++i) {
      const CmRect& r = corridors[i % corridors.size()];
      const int k = i / static_cast<int>(corridors.size());
      const double f = 0.15 + 0.7 * (k + 0.5) / per_corridor;  // along the corridor
      const bool along_x = r.Width() >= r.Height();
      const double x = along_x ? Metres(r.x0) + f * Metres(r.Width()) : 0.5 * Metres(r.x0 + r.x1);
      const double y = along_x ? 0.5 * Metres(r.y0 + r.y1) : Metres(r.y0) + f * Metres(r.Height());
      const double yaw = (along_x ? 0.0 : M_PI / 2) + (i % 2 == 1 ? M_PI : 0.0);
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = Eigen::Vector3d(x, y, options.height_m);
      pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      poses->push_back(pose);
    }
  }
  return scene;
}

RadarBenchResult BenchRadar(const RadarBenchOptions& options, const ConstructionLibrary& library) {
  std::string error;
  RequireInput(options.IsValid(&error), "radar bench options", error);
  RadarBenchResult result;
  std::vector<Eigen::Isometry3d> poses;
  const TriangleMesh mesh =
      RadarBenchScene(options, library, options.frames, &poses, &result.floor_area_m2);
  result.triangles = mesh.num_triangles();
  const auto scene = EmbreeScene::Create(mesh);
  const RadarSimulator simulator(*scene, library, options.radar, options.simulator);
  const double speed = 1.0;  // m/s along the sensor's x axis

  // Pass 1, the figure: whole frames as the simulator runs them.
  RadarTiming timing;
  size_t points = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d velocity = poses[i].linear() * Eigen::Vector3d(speed, 0, 0);
    points += simulator.Simulate(poses[i], velocity, options.seed + i, &timing).points.size();
  }
  const double frame_s = timing.total_s();

  // Pass 2, the rays the tracer issued, and bare Embree: the same batches, nothing else.
  double bare_s = 0;
  PathTracerStats stats;
  for (size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d velocity = poses[i].linear() * Eigen::Vector3d(speed, 0, 0);
    RayLog log;
    stats.ray_log = &log;
    simulator.tracer().Trace(poses[i], velocity, &stats);
    std::vector<RayHit> hits;
    std::vector<uint8_t> occluded;
    const double t0 = ThreadCpuSeconds();
    for (const std::vector<Ray>& batch : log.intersect_batches) scene->Intersect(batch, &hits);
    for (const std::vector<Ray>& batch : log.occluded_batches) scene->Occluded(batch, &occluded);
    bare_s += ThreadCpuSeconds() - t0;
  }

  const double n = static_cast<double>(poses.size());
  result.frames = static_cast<int>(poses.size());
  result.frames_per_s_one_core = frame_s > 0 ? n / frame_s : 0;
  const auto ms = [n](double s) { return 1e3 * s / n; };
  result.tracing_ms = ms(timing.tracing_s);
  result.synthesis_ms = ms(timing.signal.synthesis_s());
  result.noise_ms = ms(timing.signal.noise_s);
  result.noise_fft_ms = ms(timing.signal.noise_fft_s);
  result.paths_ms = ms(timing.signal.paths_s);
  result.fft_cfar_ms = ms(timing.signal.detection_s);
  result.image_ms = ms(timing.signal.image_s);
  result.labelling_ms = ms(timing.labelling_s);
  result.bare_embree_ms = ms(bare_s);
  result.ratio_to_bare_embree = bare_s > 0 ? frame_s / bare_s : 0;
  result.rays_intersected_per_frame = static_cast<double>(stats.rays_intersected) / n;
  result.rays_occluded_per_frame = static_cast<double>(stats.rays_occluded) / n;
  result.shadow_rays_per_frame = static_cast<double>(stats.shadow_rays) / n;
  result.paths_per_frame = static_cast<double>(timing.paths) / n;
  result.points_per_frame = static_cast<double>(points) / n;
  return result;
}

std::string RadarBenchResult::ToString() const {
  std::ostringstream s;
  s << "radar bench: " << frames << " frames in a generated office of " << floor_area_m2 << " m^2 ("
    << triangles << " triangles)\n"
    << "frames/s (one core) " << frames_per_s_one_core << "\n"
    << "per frame, ms: tracing " << tracing_ms << ", synthesis " << synthesis_ms << " (noise "
    << noise_ms << ", its FFTs " << noise_fft_ms << ", paths " << paths_ms << "), CFAR+angles "
    << fft_cfar_ms << ", range-azimuth image " << image_ms << ", ghost labels " << labelling_ms
    << "\n"
    << "bare Embree " << bare_embree_ms << " ms/frame; ratio frame / bare Embree "
    << ratio_to_bare_embree << "\n"
    << "per frame: " << rays_intersected_per_frame << " intersect + " << rays_occluded_per_frame
    << " occluded rays (" << shadow_rays_per_frame << " of them shadow rays), " << paths_per_frame
    << " paths, " << points_per_frame << " points";
  return s.str();
}

std::string RadarBenchResult::ToJson() const {
  const Json json = {{"frames", frames},
                     {"floor_area_m2", floor_area_m2},
                     {"triangles", triangles},
                     {"frames_per_s_one_core", frames_per_s_one_core},
                     {"tracing_ms", tracing_ms},
                     {"synthesis_ms", synthesis_ms},
                     {"noise_ms", noise_ms},
                     {"noise_fft_ms", noise_fft_ms},
                     {"paths_ms", paths_ms},
                     {"fft_cfar_ms", fft_cfar_ms},
                     {"image_ms", image_ms},
                     {"labelling_ms", labelling_ms},
                     {"bare_embree_ms", bare_embree_ms},
                     {"ratio_to_bare_embree", ratio_to_bare_embree},
                     {"rays_intersected_per_frame", rays_intersected_per_frame},
                     {"rays_occluded_per_frame", rays_occluded_per_frame},
                     {"shadow_rays_per_frame", shadow_rays_per_frame},
                     {"paths_per_frame", paths_per_frame},
                     {"points_per_frame", points_per_frame}};
  return JsonLine(json);
}

}  // namespace millimap
