#include "sim/lidar/lidar_scan.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sim/core/random.h"

namespace millimap {

std::string LidarSweep::ToString() const {
  std::ostringstream s;
  s << "LidarSweep(" << beams << " beams: " << surface_returns << " surface, " << smoke_returns
    << " smoke, " << dropouts << " dropouts)";
  return s.str();
}

std::vector<LidarSurface> LidarSurfacesForMesh(const TriangleMesh& mesh,
                                               const ConstructionLibrary& library) {
  std::vector<LidarSurface> surfaces;
  for (const std::string& name : mesh.construction_names) {
    surfaces.push_back(library.Require(name, "scene mesh").lidar);
  }
  return surfaces;
}

LidarSimulator::LidarSimulator(const LidarConfig& config, const EmbreeScene& scene,
                               std::vector<LidarSurface> surfaces)
    : model_(config), scene_(scene), surfaces_(std::move(surfaces)) {
  if (surfaces_.size() < scene.mesh().construction_names.size()) {
    throw std::invalid_argument("LidarSimulator: fewer lidar surfaces than mesh constructions");
  }
  const int rings = config.ring_count, columns = config.AzimuthCount();
  directions_.reserve(static_cast<size_t>(rings) * columns);
  for (int c = 0; c < columns; ++c) {
    for (int r = 0; r < rings; ++r) directions_.push_back(config.BeamDirection(r, c));
  }
}

LidarSweep LidarSimulator::Scan(const Eigen::Isometry3d& world_T_sensor, const SmokeField& smoke,
                               double time_s, uint64_t seed) const {
  const LidarConfig& config = model_.config();
  const int beams = static_cast<int>(directions_.size());
  const int layers = config.max_surface_layers;
  const Eigen::Vector3d origin = world_T_sensor.translation();
  const Eigen::Matrix3d rotation = world_T_sensor.rotation();

  // Surfaces met by each beam, `layers` slots per beam.
  std::vector<BeamSurface> met(static_cast<size_t>(beams) * layers);
  std::vector<int> met_count(beams, 0);
  // An element whose transmissive front face the beam has entered; its next face is the exit.
  std::vector<int64_t> inside(beams, -1);

  std::vector<Ray> rays(beams);
  std::vector<int> beam_of(beams);
  for (int b = 0; b < beams; ++b) {
    rays[b].origin = origin.cast<float>();
    rays[b].direction = (rotation * directions_[b]).cast<float>();
    rays[b].t_near = 0.0f;
    rays[b].t_far = static_cast<float>(config.max_range_m);
    beam_of[b] = b;
  }
  std::vector<RayHit> hits;
  // Pass after pass, re-cast the beams that went through glass from just beyond the hit. A pane
  // has two faces, so allow two passes per surface layer.
  constexpr float kStepBeyond = 1e-4f;  // m past a hit, to leave its face
  for (int pass = 0; pass < 2 * layers && !rays.empty(); ++pass) {
    scene_.Intersect(rays, &hits);
    size_t kept = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
      const RayHit& hit = hits[i];
      if (!hit.hit) continue;
      const int b = beam_of[i];
      const LidarSurface& surface = surfaces_.at(hit.construction);
      bool recast = false;
      if (inside[b] == static_cast<int64_t>(hit.element)) {
        // Exit face of the pane just entered: its transmittance was counted at the front.
        inside[b] = -1;
        recast = true;
      } else {
        BeamSurface& s = met[static_cast<size_t>(b) * layers + met_count[b]++];
        s.range_m = hit.distance;
        s.reflectance = surface.reflectance;
        s.transmittance = surface.transmittance;
        s.cos_incidence = std::max(1e-6f, std::abs(hit.normal.dot(rays[i].direction)));
        recast = surface.transmittance > 0 && met_count[b] < layers;
        if (recast) inside[b] = hit.element;
      }
      if (recast) {
        Ray next = rays[i];
        next.t_near = hit.distance + kStepBeyond;
        rays[kept] = next;
        beam_of[kept] = b;
        ++kept;
      }
    }
    rays.resize(kept);
    beam_of.resize(kept);
  }

  LidarSweep scan;
  scan.time = time_s;
  scan.beams = beams;
  scan.points.reserve(beams);
  for (int b = 0; b < beams; ++b) {
    const Eigen::Vector3d direction = rotation * directions_[b];
    const BeamReturn r = model_.Evaluate(&met[static_cast<size_t>(b) * layers], met_count[b], smoke,
                                         origin, direction, time_s);
    if (r.kind == LidarReturnKind::kNone) {
      ++scan.dropouts;
      continue;
    }
    (r.kind == LidarReturnKind::kSmoke ? scan.smoke_returns : scan.surface_returns)++;
    // Range noise: Gaussian with the config's sigma, one stream per beam.
    Random random(seed, static_cast<uint64_t>(b));
    const double range = std::max(0.0, r.range_m + random.Normal(0.0, config.range_noise_sigma_m));
    const Eigen::Vector3d p = directions_[b] * range;
    LidarPoint point;
    point.x = static_cast<float>(p.x());
    point.y = static_cast<float>(p.y());
    point.z = static_cast<float>(p.z());
    point.intensity = static_cast<float>(r.intensity);
    point.ring = b % config.ring_count;
    scan.points.push_back(point);
    scan.kinds.push_back(r.kind);
  }
  return scan;
}

}  // namespace millimap
