#pragma once
// Shooting-and-bouncing-rays path tracer for the FMCW radar (sim/radar/tracer/radar_path.h holds
// the path contract). From the sensor, rays are launched over a beam grid wider than the 3 dB field
// of view; each is followed through up to `max_bounces` reflections, splitting at every hit into a
// specular (coherent) reflection and a transmission through the thin layered construction, with
// coefficients from the transfer-matrix tables at the hit's incidence angle.
// Two kinds of return reach the receiver:
// - coherent specular paths, captured by a reception sphere of radius L * spacing around the
//   receiver (Seidel & Rappaport, IEEE Trans. Veh. Technol. 1994) and kept once per sequence of
//   surfaces, with the image-method amplitude gain = (prod of coefficients) lambda / (4 pi L);
// - diffuse returns, a next-event connection from every hit back to the receiver, weighted by the
//   directive lobe around the specular direction (directive_scattering.h):
//   |gain|^2 = lambda^2 |prod|^2 |R|^2 (1 - rho^2) p(psi) dOmega / ((4 pi d)^2),
//   with dOmega the launch ray's solid angle and d the connection length. A hit straight from
//   the sensor needs no shadow ray (the way back is the launch ray's own segment, which met
//   nothing before the hit). Any other connection's shadow ray is traced like a transmitted
//   branch: each thin construction it crosses multiplies the return by its transmission
//   coefficient at the crossing's incidence (so a target behind a pane comes back through it,
//   attenuated by its |T|^2 each way), and it stops where the return would fall below
//   min_return_gain2 (a concrete wall) or at max_interactions. A shadow ray that any hit would
//   stop (no interaction left, or a return too weak for the scene's most transparent
//   construction, SurfaceResponseTable::MaxTransmission2, to pass) is an occlusion query
//   (rtcOccluded): the same returns, found without the closest hit.
// A captured path's length is the image distance: sqrt((unfolded length to the ray's closest
// approach)^2 + miss^2). A ray transmitted through a slab's main face (TriangleTag::slab_thickness,
// up to 60 degrees of incidence) resumes beyond the opposite face in the same Embree query, by
// skipping hits nearer than thickness / cos(theta); elsewhere a second query finds where it leaves
// the element. The two give the same paths (tested).
// A return after two or more reflections lands at half its total length along its arrival
// direction: the ghosts behind walls emerge from these paths, nothing is added by hand.
// Each frame's trace is one structure (FrameTrace, path_tracer.cpp) that steps the wave of
// branches through Embree; a branch meets its hit in named steps: the shadow ray's, specular
// capture, diffuse connection, specular continuation and transmission.

#include <Eigen/Geometry>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/radar/tracer/beam_grid.h"
#include "sim/radar/tracer/radar_path.h"
#include "sim/radar/tracer/surface_response.h"
#include "sim/scene/embree/embree_scene.h"

namespace millimap {

struct PathTracerOptions {
  BeamGridOptions beam;               // launch directions
  int max_bounces = 3;                // reflections per path
  int max_interactions = 6;           // reflections plus transmissions per path
  double max_range_m = 12.0;          // m, per segment (beyond the 9 m unambiguous range)
  double min_relative_power = 1e-8;   // a branch whose power fraction falls below is dropped
  double polarization_deg = 90.0;  // E-field angle from the sensor's y axis toward z (90: vertical)
  bool specular = true;               // coherent reflections (reception sphere)
  bool diffuse = true;                // next-event diffuse returns
  bool transmission = true;           // rays through thin constructions
  double diffuse_lobe_alpha = 4.0;    // directive lobe exponent; Degli-Esposti et al. 2007 fit
                                      // alpha_R of about 3 to 4 to building walls
  double min_return_gain2 = 0;        // a return whose |gain|^2 is below this is not kept, nor
                                      // its shadow ray traced (0: all kept; RadarSimulator sets
                                      // it from RadarSimulatorOptions::min_path_snr_db)
  // The IF band (if_filter.h) as path lengths: a return longer than `passband_length_m` (0: no
  // limit) beats beyond the decimation filter's pass band, so `stopband_gain2` multiplies its
  // |gain|^2 in the min_return_gain2 test (RadarSimulator sets both from the radar config).
  double passband_length_m = 0;
  double stopband_gain2 = 1;
  // A diffuse return that fails this test when it is formed (its length, gain and directions
  // known) is not kept, nor its shadow ray traced. RadarSimulator passes the SNR floor that its
  // DropWeakPaths applies after the trace, which the rest of the trace can only make harder to
  // pass: the shadow ray's transmissions and the smoke only attenuate. Empty: no such test.
  std::function<bool(const RadarPath&)> keep_return;
  // Shadow rays that any hit would stop as occlusion queries (false: as closest-hit queries; the
  // paths are the same either way).
  bool occlusion_queries = true;

  // The rules of PathTracerFields(), then max_interactions against max_bounces and the members
  // RadarSimulator sets.
  bool IsValid(std::string* error) const;
};

// The keys of the radar YAML's simulation: section that fill PathTracerOptions, with their rules
// and comments (sim/core/field_table.h), the beam's as "beam_spacing_deg", ...; the members that
// RadarSimulator sets (min_return_gain2, passband_length_m, stopband_gain2) are not keys.
const FieldTable<PathTracerOptions>& PathTracerFields();

// The Embree queries of a trace, batch by batch as the tracer issued them: the benchmark replays
// them through bare EmbreeScene batch calls to weigh the tracer's own logic.
struct RayLog {
  std::vector<std::vector<Ray>> intersect_batches;  // closest-hit batches, in order
  std::vector<std::vector<Ray>> occluded_batches;   // occlusion batches, in order
};

// How a frame's tracing went, for the benchmark's time split.
struct PathTracerStats {
  size_t rays_intersected = 0;  // Embree closest-hit queries, shadow rays included
  size_t rays_occluded = 0;     // Embree occlusion queries: the shadow rays any hit would stop
  size_t shadow_rays = 0;       // the diffuse returns' shadow rays, by either query
  size_t paths = 0;
  RayLog* ray_log = nullptr;    // when set, every batch is appended to it
};

class RadarPathTracer {
 public:
  // `scene` and `library` must outlive the tracer. `frequency_hz`: carrier for the coefficients.
  RadarPathTracer(const EmbreeScene& scene, const ConstructionLibrary& library, double frequency_hz,
                  PathTracerOptions options);

  // Paths for a sensor at `sensor_to_world`, moving with `velocity_world` (m/s), directions
  // in the sensor frame. Thread-safe.
  std::vector<RadarPath> Trace(const Eigen::Isometry3d& sensor_to_world,
                               const Eigen::Vector3d& velocity_world,
                               PathTracerStats* stats = nullptr) const;

  const PathTracerOptions& options() const { return options_; }
  double wavelength_m() const { return wavelength_; }

 private:
  const EmbreeScene& scene_;
  PathTracerOptions options_;
  double frequency_hz_;
  double wavelength_;
  SurfaceResponseTable surfaces_;
  std::vector<BeamRay> beam_;
};

}  // namespace millimap
