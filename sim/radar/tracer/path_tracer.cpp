#include "sim/radar/tracer/path_tracer.h"

#include <cmath>
#include <map>

#include "sim/core/complex_product.h"
#include "sim/core/error.h"
#include "sim/core/physical_constants.h"
#include "sim/core/polynomial_acos.h"
#include "sim/materials/construction_response.h"
#include "sim/radar/tracer/directive_scattering.h"

namespace millimap {
namespace {

constexpr double kSurfaceOffset = 1e-4;  // m, new rays start this far off the surface
constexpr double kMinSlabStepCos = 0.5;  // slab steps up to 60 degrees of incidence

// A ray in flight: where it starts, the unfolded length from the transmitter to there, and the
// product of the coherent coefficients it has met.
struct Branch {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;
  double length = 0;
  std::complex<double> factor{1, 0};
  int reflections = 0;
  int interactions = 0;
  size_t launch = 0;     // index into the beam grid
  uint32_t element = 0;  // last reflecting element
  SemanticClass semantic_class = SemanticClass::kOther;
  PathReflection reflection;  // last reflection (for the chirp-wide spectrum)
  uint64_t surfaces = 0;      // hash of the sequence of surfaces met (dedupes captures)
  // Element whose solid the ray is crossing after a transmission: the transfer matrix already
  // covers the whole construction, so its far face is passed without a second interaction.
  // The slab's thickness is travelled at c (its extra group delay is neglected).
  int64_t inside_element = -1;
  // Hits nearer than this are not looked for: a ray transmitted through a slab's main face
  // resumes beyond the parallel face opposite, thickness / cos(theta) on, in the same query.
  double t_near = 0;
  double t_far = 0;  // m, how far the query looks
  // A shadow ray (next-event connection back to the receiver) carries the index of its pending
  // diffuse return; -1 for a propagating branch. `factor` is then the product of the
  // transmission coefficients of the thin constructions it has crossed.
  int32_t shadow_of = -1;
  // A shadow ray whose return any hit would stop (AnyHitStops): an occlusion query answers it.
  bool occlusion_only = false;
};

// Nearest integer, halves away from zero, as std::lround, without the libm call.
int64_t RoundToInt(double x) { return static_cast<int64_t>(x + (x >= 0 ? 0.5 : -0.5)); }

// The surface a hit lies on: element + plane (normal to 0.01, offset to 1 cm), FNV-combined into
// the hash of the surfaces met before; Mix() then adds whether the ray was transmitted there.
struct SurfaceHash {
  uint64_t h;
  SurfaceHash(uint64_t seed, uint32_t element, const Eigen::Vector3d& normal,
              const Eigen::Vector3d& point) {
    const int64_t parts[5] = {static_cast<int64_t>(element), RoundToInt(normal.x() * 100),
                              RoundToInt(normal.y() * 100), RoundToInt(normal.z() * 100),
                              RoundToInt(normal.dot(point) * 100)};
    h = seed ^ 0xcbf29ce484222325ULL;
    for (int64_t p : parts) h = (h ^ static_cast<uint64_t>(p)) * 0x100000001b3ULL;
  }
  uint64_t Mix(bool transmitted) const { return (h ^ (transmitted ? 1 : 0)) * 0x100000001b3ULL; }
};

struct Capture {
  RadarPath path;
  double miss = 0;
};

// Transmission of the field through the construction hit: TE and TM mixed by the field's share
// perpendicular to the plane of incidence (kept along the path: no depolarisation).
struct HitResponse {
  double cos_i = 1;
  double incidence = 0;
  double te = 1;
  SurfaceCoefficients k;
};

// Buffers of one Trace call, kept per thread so their capacity is reused frame after frame
// (allocating them anew cost more than the tracer's arithmetic).
struct TraceScratch {
  std::vector<Branch> wave, next;
  std::vector<Ray> rays, occlusion_rays;
  std::vector<RayHit> hits;
  std::vector<uint8_t> occluded;
  std::vector<uint32_t> slot;          // per branch of the wave: its ray in `rays` or
                                       // `occlusion_rays`
  std::vector<HitResponse> responses;  // per hit that interacts, of the batch
  std::vector<RadarPath> pending;      // diffuse returns whose shadow rays are in flight
  std::vector<int32_t> received;       // of those, the ones that reached the receiver, in order
};

// What every frame's trace reads: the tracer's scene, options and tables.
struct TracerParts {
  const EmbreeScene& scene;
  const PathTracerOptions& options;
  const SurfaceResponseTable& surfaces;
  const std::vector<BeamRay>& beam;
  double frequency_hz;
  double wavelength;
  double max_transmission2;  // the largest |T|^2 of any construction at any incidence
};

// Where a propagating branch meets a construction, and what the construction does there.
struct Interaction {
  Eigen::Vector3d x, n;  // hit point and normal (world)
  HitResponse response;
  std::complex<double> r;     // reflection coefficient, TE and TM mixed
  std::complex<double> tr;    // transmission coefficient, likewise
  double rho = 1;             // roughness's specular factor
  double length = 0;          // unfolded length from the transmitter to x
  Eigen::Vector3d reflected;  // the specular direction
  PathReflection reflection;
  SurfaceHash surface;
};

// One frame's trace: the sensor's pose and field, the thresholds, the wave of branches in
// flight, the captured specular paths and the diffuse returns whose shadow rays are on their way.
// Run() launches the beam grid and steps the wave through Embree until no branch is left; each
// branch meets its hit in one of the named steps below.
class FrameTrace {
 public:
  FrameTrace(const TracerParts& parts, const Eigen::Isometry3d& sensor_to_world,
             const Eigen::Vector3d& velocity_world, TraceScratch* scratch)
      : p_(parts),
        o_(parts.options),
        rotation_(sensor_to_world.linear()),
        rx_(sensor_to_world.translation()),
        velocity_(rotation_.transpose() * velocity_world),
        e_field_(rotation_ * Eigen::Vector3d(0, std::cos(o_.polarization_deg * M_PI / 180.0),
                                             std::sin(o_.polarization_deg * M_PI / 180.0))),
        capture_angle_(o_.beam.spacing_deg * M_PI / 180.0),
        max_length_(2 * o_.max_range_m),
        band_floor_(o_.min_return_gain2 / o_.stopband_gain2),
        s_(*scratch) {}

  std::vector<RadarPath> Run(PathTracerStats* stats) {
    Launch();
    while (!s_.wave.empty()) {
      IntersectWave(stats);
      s_.next.clear();
      for (size_t i = 0; i < s_.wave.size(); ++i) {
        const Branch& b = s_.wave[i];
        const uint32_t j = s_.slot[i];
        if (b.occlusion_only) {
          if (!s_.occluded[j]) Receive(b);
        } else if (b.shadow_of >= 0) {
          FollowShadowRay(b, s_.hits[j], s_.responses[j]);
        } else {
          FollowBranch(b, s_.hits[j], s_.responses[j]);
        }
      }
      s_.wave.swap(s_.next);
    }
    std::vector<RadarPath> paths;
    paths.reserve(s_.received.size() + captures_.size());
    for (int32_t i : s_.received) paths.push_back(s_.pending[i]);
    for (auto& [key, capture] : captures_) paths.push_back(capture.path);
    if (stats != nullptr) stats->paths += paths.size();
    return paths;
  }

 private:
  // One branch per ray of the beam grid, from the sensor.
  void Launch() {
    s_.wave.clear();
    s_.pending.clear();
    s_.received.clear();
    for (size_t i = 0; i < p_.beam.size(); ++i) {
      Branch b;
      b.origin = rx_;
      b.direction = rotation_ * p_.beam[i].direction;
      b.launch = i;
      b.t_far = o_.max_range_m;
      s_.wave.push_back(b);
    }
  }

  // The wave's hits in one Embree batch, then the surface responses of those that interact (a
  // construction met, not the far face of the one being crossed, by a branch with interactions
  // left), in a loop of their own: their table reads miss the cache, and here the misses of many
  // hits overlap instead of stalling the branching that follows.
  void IntersectWave(PathTracerStats* stats) {
    const std::vector<Branch>& wave = s_.wave;
    s_.rays.clear();
    s_.occlusion_rays.clear();
    s_.slot.resize(wave.size());
    for (size_t i = 0; i < wave.size(); ++i) {
      std::vector<Ray>& batch = wave[i].occlusion_only ? s_.occlusion_rays : s_.rays;
      s_.slot[i] = static_cast<uint32_t>(batch.size());
      Ray& ray = batch.emplace_back();
      ray.origin = wave[i].origin.cast<float>();
      ray.direction = wave[i].direction.cast<float>();
      ray.t_near = static_cast<float>(wave[i].t_near);
      ray.t_far = static_cast<float>(wave[i].t_far);
    }
    p_.scene.Intersect(s_.rays, &s_.hits);
    if (!s_.occlusion_rays.empty()) p_.scene.Occluded(s_.occlusion_rays, &s_.occluded);
    if (stats != nullptr) {
      stats->rays_intersected += s_.rays.size();
      stats->rays_occluded += s_.occlusion_rays.size();
      for (const Branch& b : wave) stats->shadow_rays += b.shadow_of >= 0;
      if (stats->ray_log != nullptr) {
        stats->ray_log->intersect_batches.push_back(s_.rays);
        if (!s_.occlusion_rays.empty()) {
          stats->ray_log->occluded_batches.push_back(s_.occlusion_rays);
        }
      }
    }
    s_.responses.resize(s_.rays.size());
    for (size_t i = 0; i < wave.size(); ++i) {
      if (wave[i].occlusion_only) continue;
      const RayHit& hit = s_.hits[s_.slot[i]];
      if (hit.hit && static_cast<int64_t>(hit.element) != wave[i].inside_element &&
          wave[i].interactions < o_.max_interactions) {
        s_.responses[s_.slot[i]] = Respond(wave[i], hit);
      }
    }
  }

  // |gain|^2 floor of a return of total length `length`: raised beyond the IF pass band.
  double FloorAt(double length) const {
    return o_.passband_length_m > 0 && length > o_.passband_length_m ? band_floor_
                                                                     : o_.min_return_gain2;
  }

  HitResponse Respond(const Branch& b, const RayHit& hit) const {
    HitResponse h;
    const Eigen::Vector3d n = hit.normal.cast<double>();
    h.cos_i = std::min(1.0, std::abs(n.dot(b.direction)));
    h.incidence = PolynomialAcos(h.cos_i);
    h.k = p_.surfaces.At(hit.construction, h.incidence);
    const Eigen::Vector3d s = b.direction.cross(n);
    const double s_norm2 = s.squaredNorm();
    const double e_s = e_field_.dot(s);
    h.te = s_norm2 < 1e-18 ? 1.0 : e_s * e_s / s_norm2;
    return h;
  }

  // `toward_source`: unit vector, world frame, from the receiver back along the last leg.
  void FinishPath(RadarPath* path, const Branch& b, const Eigen::Vector3d& toward_source) const {
    path->departure = p_.beam[b.launch].direction;
    path->arrival = rotation_.transpose() * toward_source;
    // f_D = -(1/lambda) dL/dt; both ends of the path move with the sensor.
    path->doppler_hz = velocity_.dot(path->departure + path->arrival) / p_.wavelength;
  }

  // The branch that carries `b` on through the thin construction it hit: past a slab's main face
  // (not too oblique, so the far face is not passed by far near the slab's edges) one query
  // reaches beyond the opposite face; elsewhere (ends, jambs, objects) a second query finds where
  // the ray leaves the element.
  Branch Through(const Branch& b, const RayHit& hit, const Eigen::Vector3d& x,
                 const Eigen::Vector3d& n, double cos_i) const {
    Branch child = b;
    child.origin = x - kSurfaceOffset * n;
    child.length = b.length + hit.distance - kSurfaceOffset * n.dot(b.direction);
    child.t_far = b.t_far - hit.distance;
    child.interactions = b.interactions + 1;
    const float slab = p_.scene.mesh().tags[hit.triangle].slab_thickness;
    if (slab > 0 && cos_i >= kMinSlabStepCos) {
      child.inside_element = -1;
      child.t_near = slab / cos_i + 2 * kSurfaceOffset;
    } else {
      child.inside_element = hit.element;
      child.t_near = 0;
    }
    return child;
  }

  // Whether any hit would stop shadow ray `b` of `path` in FollowShadowRay: no transmission
  // left, or too weak a return for even the most transparent construction to pass (with a
  // margin for the rounding of the product). Not for a ray inside an element, whose far face
  // it passes.
  bool AnyHitStops(const Branch& b, const RadarPath& path) const {
    return o_.occlusion_queries && b.inside_element < 0 &&
           (!o_.transmission || b.interactions >= o_.max_interactions ||
            std::norm(Times(path.gain, b.factor)) * p_.max_transmission2 * (1 + 1e-9) <
                FloorAt(path.length_m));
  }

  // A shadow ray that met nothing: its return is received, with the transmissions it crossed.
  void Receive(const Branch& b) {
    RadarPath& path = s_.pending[b.shadow_of];
    path.gain = Times(path.gain, b.factor);
    s_.received.push_back(b.shadow_of);
  }

  // Shadow step: the diffuse return is received when nothing more lies before the receiver; a
  // thin construction on the way transmits it (both ways then: the launch ray took its
  // transmission already), anything else, or too weak a remainder, stops it.
  void FollowShadowRay(const Branch& b, const RayHit& hit, const HitResponse& h) {
    RadarPath& path = s_.pending[b.shadow_of];
    if (!hit.hit) {
      Receive(b);
      return;
    }
    const Eigen::Vector3d x = b.origin + hit.distance * b.direction;
    const Eigen::Vector3d n = hit.normal.cast<double>();
    if (static_cast<int64_t>(hit.element) == b.inside_element) {
      Branch on = b;
      on.origin = x + kSurfaceOffset * b.direction;
      on.t_far = b.t_far - hit.distance - kSurfaceOffset;
      on.inside_element = -1;
      on.t_near = 0;
      on.occlusion_only = AnyHitStops(on, path);
      if (on.t_far > 0) s_.next.push_back(on);
      return;
    }
    if (!o_.transmission || b.interactions >= o_.max_interactions) return;
    const std::complex<double> tr = h.te * h.k.t_te + (1 - h.te) * h.k.t_tm;
    Branch on = Through(b, hit, x, n, h.cos_i);
    on.factor = Times(b.factor, tr);
    if (std::norm(Times(path.gain, on.factor)) < FloorAt(path.length_m) || on.t_far <= on.t_near) {
      return;
    }
    on.occlusion_only = AnyHitStops(on, path);
    s_.next.push_back(on);
  }

  // A propagating branch: its specular capture on the way to the hit, then, at the hit, the
  // far face of the element it is crossing, or an interaction (diffuse connection, specular
  // continuation, transmission).
  void FollowBranch(const Branch& b, const RayHit& hit, const HitResponse& h) {
    CaptureSpecular(b, hit.hit ? hit.distance : o_.max_range_m);
    if (!hit.hit) return;
    if (static_cast<int64_t>(hit.element) == b.inside_element) {
      Branch on = b;
      on.origin = b.origin + (hit.distance + kSurfaceOffset) * b.direction;
      on.length = b.length + hit.distance + kSurfaceOffset;
      on.t_far = o_.max_range_m;
      on.inside_element = -1;
      on.t_near = 0;
      s_.next.push_back(on);
      return;
    }
    if (b.interactions >= o_.max_interactions) return;
    const Interaction at = Interact(b, hit, h);
    if (b.reflections < o_.max_bounces) {
      ConnectDiffuse(b, hit, at);
      ContinueSpecular(b, hit, at);
    }
    Transmit(b, hit, at);
  }

  Interaction Interact(const Branch& b, const RayHit& hit, const HitResponse& h) const {
    const Eigen::Vector3d x = b.origin + hit.distance * b.direction;
    const Eigen::Vector3d n = hit.normal.cast<double>();
    const Construction& construction = p_.surfaces.construction(hit.construction);
    const std::complex<double> r = h.te * h.k.r_te + (1 - h.te) * h.k.r_tm;
    return Interaction{
        x,
        n,
        h,
        r,
        h.te * h.k.t_te + (1 - h.te) * h.k.t_tm,
        construction.roughness_rms_m > 0
            ? RoughnessSpecularFactorFromCos(construction.roughness_rms_m, p_.frequency_hz, h.cos_i)
            : 1.0,
        b.length + hit.distance,
        b.direction - 2 * b.direction.dot(n) * n,
        PathReflection{static_cast<int32_t>(hit.construction), h.incidence, h.te, r},
        SurfaceHash(b.surfaces, hit.element, n, x)};
  }

  // Specular capture: does this reflected segment, up to `hit_distance`, pass through the
  // reception sphere? One path is kept per sequence of surfaces, the one of least miss.
  void CaptureSpecular(const Branch& b, double hit_distance) {
    if (!o_.specular || b.reflections < 1) return;
    const Eigen::Vector3d v = rx_ - b.origin;
    const double t = v.dot(b.direction);
    if (!(t > 0 && t < hit_distance)) return;
    const double miss = (v - t * b.direction).norm();
    // Image method: unfolded, the transmitter's image lies on the ray's line, b.length + t
    // behind its closest approach to the receiver, and the receiver `miss` off that line.
    const double unfolded = b.length + t;
    const double length = std::sqrt(unfolded * unfolded + miss * miss);
    const double spread = p_.wavelength / (4 * M_PI * length);
    if (!(miss < unfolded * capture_angle_ &&
          std::norm(b.factor) * spread * spread >= FloorAt(length))) {
      return;
    }
    Capture c;
    c.miss = miss;
    c.path.length_m = length;
    c.path.gain = b.factor * spread;
    c.path.bounces = b.reflections;
    c.path.last_element = b.element;
    c.path.last_class = b.semantic_class;
    c.path.last_reflection = b.reflection;
    FinishPath(&c.path, b, -b.direction);
    auto [it, inserted] = captures_.emplace(b.surfaces, c);
    if (!inserted && miss < it->second.miss) it->second = c;
  }

  // Diffuse connection: the return from the hit back to the receiver, if it lies in front of
  // the surface, pending until its shadow ray (launched here) reaches the receiver.
  void ConnectDiffuse(const Branch& b, const RayHit& hit, const Interaction& at) {
    const Eigen::Vector3d u = rx_ - at.x;
    const double d = u.norm();
    if (!(o_.diffuse && u.dot(at.n) > 0 && at.length + d <= max_length_)) return;
    const Eigen::Vector3d u_hat = u / d;
    const double density = DirectiveLobeDensity(at.reflected.dot(u_hat), o_.diffuse_lobe_alpha);
    const double power = (1 - at.rho * at.rho) * density * p_.beam[b.launch].solid_angle_sr;
    const std::complex<double> coefficient = Times(b.factor, at.r);
    const double spread = p_.wavelength / (4 * M_PI * d);
    const double relative = std::norm(coefficient) * power;
    if (!(relative > o_.min_relative_power * 1e-3 &&
          relative * spread * spread >= FloorAt(at.length + d))) {
      return;
    }
    RadarPath path;
    path.length_m = at.length + d;
    path.gain = coefficient * std::sqrt(power) * spread;
    path.bounces = b.reflections + 1;
    path.last_element = hit.element;
    path.last_class = hit.semantic_class;
    path.last_reflection = at.reflection;
    FinishPath(&path, b, -u_hat);
    if (o_.keep_return && !o_.keep_return(path)) return;
    if (b.interactions == 0) {
      // A hit straight from the sensor: the way back is the launch ray's own segment, which met
      // nothing before the hit, so the return is received with no shadow ray.
      s_.received.push_back(static_cast<int32_t>(s_.pending.size()));
      s_.pending.push_back(path);
      return;
    }
    Branch shadow;
    shadow.origin = at.x + kSurfaceOffset * at.n;
    shadow.direction = u_hat;
    shadow.t_far = d - 2 * kSurfaceOffset;
    shadow.interactions = b.interactions + 1;
    shadow.launch = b.launch;
    shadow.shadow_of = static_cast<int32_t>(s_.pending.size());
    shadow.occlusion_only = AnyHitStops(shadow, path);
    s_.pending.push_back(path);
    s_.next.push_back(shadow);
  }

  // Specular continuation: the coherent reflection, on from the hit.
  void ContinueSpecular(const Branch& b, const RayHit& hit, const Interaction& at) {
    Branch child = b;
    child.factor = Times(b.factor, at.r) * at.rho;
    if (!(std::norm(child.factor) > o_.min_relative_power && at.length < max_length_)) return;
    child.origin = at.x + kSurfaceOffset * at.n;
    child.direction = at.reflected;
    // Lengths run from x: the offset start is that far along the new direction already.
    child.length = at.length + kSurfaceOffset * at.n.dot(at.reflected);
    child.t_far = o_.max_range_m;
    child.reflections = b.reflections + 1;
    child.interactions = b.interactions + 1;
    child.element = hit.element;
    child.semantic_class = hit.semantic_class;
    child.reflection = at.reflection;
    child.inside_element = -1;
    child.t_near = 0;
    child.surfaces = at.surface.Mix(false);
    s_.next.push_back(child);
  }

  // Transmission: on through the thin construction, straight.
  void Transmit(const Branch& b, const RayHit& hit, const Interaction& at) {
    if (!o_.transmission) return;
    Branch child = Through(b, hit, at.x, at.n, at.response.cos_i);
    child.factor = Times(b.factor, at.tr);
    child.t_far = o_.max_range_m;
    if (!(std::norm(child.factor) > o_.min_relative_power && at.length < max_length_)) return;
    child.surfaces = at.surface.Mix(true);
    s_.next.push_back(child);
  }

  const TracerParts& p_;
  const PathTracerOptions& o_;
  const Eigen::Matrix3d rotation_;
  const Eigen::Vector3d rx_;
  const Eigen::Vector3d velocity_;  // sensor frame
  const Eigen::Vector3d e_field_;   // world frame
  const double capture_angle_;      // rad: the reception sphere's radius per unfolded metre
  const double max_length_;         // m, longest path kept
  const double band_floor_;
  TraceScratch& s_;
  std::map<uint64_t, Capture> captures_;  // ordered: same bytes every run
};

}  // namespace

const FieldTable<PathTracerOptions>& PathTracerFields() {
  using P = PathTracerOptions;
  static const FieldTable<PathTracerOptions> table = Join<P>({
      {Field("max_bounces", &P::max_bounces, Within("[]", 1, 8),
             "reflections a path may have (issue default: 3)"),
       Field("max_interactions", &P::max_interactions, AnyValue(),
             "reflections plus transmissions through thin constructions per path")},
      Inline("beam_", &P::beam, BeamGridFields()),
      {Field("max_range_m", &P::max_range_m, Above(0),
             "m per segment, beyond the 9 m unambiguous range"),
       Field("min_relative_power", &P::min_relative_power, Within("()", 0, 1),
             "a branch whose power fraction falls below this is dropped"),
       Field("polarization_deg", &P::polarization_deg, AnyValue(),
             "E-field angle from the sensor's y axis toward z (90: vertical)"),
       Field("specular", &P::specular, AnyValue(), "coherent specular returns (reception sphere)"),
       Field("diffuse", &P::diffuse, AnyValue(), "next-event diffuse returns (directive lobe)"),
       Field("transmission", &P::transmission, AnyValue(), "rays through thin constructions"),
       Field("diffuse_lobe_alpha", &P::diffuse_lobe_alpha, AtLeast(0),
             "directive lobe exponent (Degli-Esposti et al. 2007 fit 3 to 4 for walls)")},
  });
  return table;
}

bool PathTracerOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (!CheckFields(PathTracerFields(), *this, error)) return false;
  if (max_interactions < max_bounces) return fail("max_interactions: expected >= max_bounces");
  if (!(min_return_gain2 >= 0)) return fail("min_return_gain2: expected >= 0");
  if (!(passband_length_m >= 0)) return fail("passband_length_m: expected >= 0");
  if (!(stopband_gain2 > 0 && stopband_gain2 <= 1))
    return fail("stopband_gain2: expected in (0, 1]");
  return true;
}

RadarPathTracer::RadarPathTracer(const EmbreeScene& scene, const ConstructionLibrary& library,
                                 double frequency_hz, PathTracerOptions options)
    : scene_(scene),
      options_(std::move(options)),
      frequency_hz_(frequency_hz),
      wavelength_(kSpeedOfLight / frequency_hz),
      surfaces_(scene.mesh().construction_names, library, frequency_hz),
      beam_(MakeBeamGrid(options_.beam)) {
  std::string error;
  if (!options_.IsValid(&error)) ThrowInputError("path tracer", error);
}

std::vector<RadarPath> RadarPathTracer::Trace(const Eigen::Isometry3d& sensor_to_world,
                                              const Eigen::Vector3d& velocity_world,
                                              PathTracerStats* stats) const {
  thread_local TraceScratch scratch;
  const TracerParts parts{
      scene_, options_, surfaces_, beam_, frequency_hz_, wavelength_, surfaces_.MaxTransmission2()};
  FrameTrace frame(parts, sensor_to_world, velocity_world, &scratch);
  return frame.Run(stats);
}

}  // namespace millimap
