#include "sim/radar/tracer/path_tracer.h"

#include <cmath>
#include <map>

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
};

// a b, as std::complex's product gives it for finite values, without its NaN test (C99 Annex G
// recovery of infinities, which no coefficient here needs).
std::complex<double> Times(std::complex<double> a, std::complex<double> b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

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
  std::vector<Ray> rays;
  std::vector<RayHit> hits;
  std::vector<HitResponse> responses;  // per hit that interacts, of the batch
  std::vector<RadarPath> pending;      // diffuse returns whose shadow rays are in flight
  std::vector<int32_t> received;       // of those, the ones that reached the receiver, in order
};

}  // namespace

bool PathTracerOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (!beam.IsValid(error)) return false;
  if (max_bounces < 1 || max_bounces > 8) return fail("max_bounces: expected 1 to 8");
  if (max_interactions < max_bounces) return fail("max_interactions: expected >= max_bounces");
  if (!(max_range_m > 0)) return fail("max_range_m: expected > 0");
  if (!(min_relative_power > 0 && min_relative_power < 1))
    return fail("min_relative_power: expected in (0, 1)");
  if (!(diffuse_lobe_alpha >= 0)) return fail("diffuse_lobe_alpha: expected >= 0");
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
  const Eigen::Matrix3d rotation = sensor_to_world.linear();
  const Eigen::Vector3d rx = sensor_to_world.translation();
  const Eigen::Vector3d velocity = rotation.transpose() * velocity_world;
  const double pol = options_.polarization_deg * M_PI / 180.0;
  const Eigen::Vector3d e_field = rotation * Eigen::Vector3d(0, std::cos(pol), std::sin(pol));
  const double capture_angle = options_.beam.spacing_deg * M_PI / 180.0;
  const double max_length = 2 * options_.max_range_m;
  // |gain|^2 floor of a return of total length `length`: raised beyond the IF pass band.
  const double band_floor = options_.min_return_gain2 / options_.stopband_gain2;
  auto floor_at = [&](double length) {
    return options_.passband_length_m > 0 && length > options_.passband_length_m
               ? band_floor
               : options_.min_return_gain2;
  };

  std::vector<RadarPath> paths;
  std::map<uint64_t, Capture> captures;  // ordered: same bytes every run
  // `toward_source`: unit vector, world frame, from the receiver back along the last leg.
  auto finish_path = [&](RadarPath& path, const Branch& b, const Eigen::Vector3d& toward_source) {
    path.departure = beam_[b.launch].direction;
    path.arrival = rotation.transpose() * toward_source;
    // f_D = -(1/lambda) dL/dt; both ends of the path move with the sensor.
    path.doppler_hz = velocity.dot(path.departure + path.arrival) / wavelength_;
  };

  thread_local TraceScratch scratch;
  std::vector<Branch>& wave = scratch.wave;
  std::vector<Branch>& next = scratch.next;
  std::vector<Ray>& rays = scratch.rays;
  std::vector<RayHit>& hits = scratch.hits;
  std::vector<RadarPath>& pending = scratch.pending;
  std::vector<HitResponse>& responses = scratch.responses;
  std::vector<int32_t>& received = scratch.received;
  wave.clear();
  pending.clear();
  received.clear();
  for (size_t i = 0; i < beam_.size(); ++i) {
    Branch b;
    b.origin = rx;
    b.direction = rotation * beam_[i].direction;
    b.launch = i;
    b.t_far = options_.max_range_m;
    wave.push_back(b);
  }
  auto respond = [&](const Branch& b, const RayHit& hit) {
    HitResponse h;
    const Eigen::Vector3d n = hit.normal.cast<double>();
    h.cos_i = std::min(1.0, std::abs(n.dot(b.direction)));
    h.incidence = PolynomialAcos(h.cos_i);
    h.k = surfaces_.At(hit.construction, h.incidence);
    const Eigen::Vector3d s = b.direction.cross(n);
    const double s_norm2 = s.squaredNorm();
    const double e_s = e_field.dot(s);
    h.te = s_norm2 < 1e-18 ? 1.0 : e_s * e_s / s_norm2;
    return h;
  };
  // The branch that carries `b` on through the thin construction it hit: past a slab's main face
  // (not too oblique, so the far face is not passed by far near the slab's edges) one query reaches
  // beyond the opposite face; elsewhere (ends, jambs, objects) a second query finds where the ray
  // leaves the element.
  auto through = [&](const Branch& b, const RayHit& hit, const Eigen::Vector3d& x,
                     const Eigen::Vector3d& n, double cos_i) {
    Branch child = b;
    child.origin = x - kSurfaceOffset * n;
    child.length = b.length + hit.distance - kSurfaceOffset * n.dot(b.direction);
    child.t_far = b.t_far - hit.distance;
    child.interactions = b.interactions + 1;
    const float slab = scene_.mesh().tags[hit.triangle].slab_thickness;
    if (slab > 0 && cos_i >= kMinSlabStepCos) {
      child.inside_element = -1;
      child.t_near = slab / cos_i + 2 * kSurfaceOffset;
    } else {
      child.inside_element = hit.element;
      child.t_near = 0;
    }
    return child;
  };

  while (!wave.empty()) {
    rays.resize(wave.size());
    for (size_t i = 0; i < wave.size(); ++i) {
      rays[i].origin = wave[i].origin.cast<float>();
      rays[i].direction = wave[i].direction.cast<float>();
      rays[i].t_near = static_cast<float>(wave[i].t_near);
      rays[i].t_far = static_cast<float>(wave[i].t_far);
    }
    scene_.Intersect(rays, &hits);
    if (stats != nullptr) {
      stats->rays_intersected += rays.size();
      for (const Branch& b : wave) stats->shadow_rays += b.shadow_of >= 0;
      if (stats->ray_log != nullptr) stats->ray_log->intersect_batches.push_back(rays);
    }

    // The surface responses first, in a loop of their own: their table reads miss the cache,
    // and here the misses of many hits overlap instead of stalling the branching below.
    responses.resize(wave.size());
    for (size_t i = 0; i < wave.size(); ++i) {
      if (hits[i].hit && static_cast<int64_t>(hits[i].element) != wave[i].inside_element) {
        responses[i] = respond(wave[i], hits[i]);
      }
    }
    next.clear();
    for (size_t i = 0; i < wave.size(); ++i) {
      const Branch& b = wave[i];
      const RayHit& hit = hits[i];
      if (b.shadow_of >= 0) {
        // A shadow ray: the return is received when nothing more lies before the receiver; a thin
        // construction on the way transmits it (both ways then: the launch ray took its
        // transmission already), anything else, or too weak a remainder, stops it.
        RadarPath& path = pending[b.shadow_of];
        if (!hit.hit) {
          path.gain = Times(path.gain, b.factor);
          received.push_back(b.shadow_of);
          continue;
        }
        const Eigen::Vector3d x = b.origin + hit.distance * b.direction;
        const Eigen::Vector3d n = hit.normal.cast<double>();
        if (static_cast<int64_t>(hit.element) == b.inside_element) {
          Branch on = b;
          on.origin = x + kSurfaceOffset * b.direction;
          on.t_far = b.t_far - hit.distance - kSurfaceOffset;
          on.inside_element = -1;
          on.t_near = 0;
          if (on.t_far > 0) next.push_back(on);
          continue;
        }
        if (!options_.transmission || b.interactions >= options_.max_interactions) continue;
        const HitResponse& h = responses[i];
        const std::complex<double> tr = h.te * h.k.t_te + (1 - h.te) * h.k.t_tm;
        Branch on = through(b, hit, x, n, h.cos_i);
        on.factor = Times(b.factor, tr);
        if (std::norm(Times(path.gain, on.factor)) < floor_at(path.length_m) ||
            on.t_far <= on.t_near) {
          continue;
        }
        next.push_back(on);
        continue;
      }
      const double hit_distance = hit.hit ? hit.distance : options_.max_range_m;

      // Coherent return: does this reflected segment pass through the reception sphere?
      if (options_.specular && b.reflections >= 1) {
        const Eigen::Vector3d v = rx - b.origin;
        const double t = v.dot(b.direction);
        if (t > 0 && t < hit_distance) {
          const double miss = (v - t * b.direction).norm();
          // Image method: unfolded, the transmitter's image lies on the ray's line, b.length + t
          // behind its closest approach to the receiver, and the receiver `miss` off that line.
          const double unfolded = b.length + t;
          const double length = std::sqrt(unfolded * unfolded + miss * miss);
          const double spread = wavelength_ / (4 * M_PI * length);
          if (miss < unfolded * capture_angle &&
              std::norm(b.factor) * spread * spread >= floor_at(length)) {
            Capture c;
            c.miss = miss;
            c.path.length_m = length;
            c.path.gain = b.factor * spread;
            c.path.bounces = b.reflections;
            c.path.last_element = b.element;
            c.path.last_class = b.semantic_class;
            c.path.last_reflection = b.reflection;
            finish_path(c.path, b, -b.direction);
            auto [it, inserted] = captures.emplace(b.surfaces, c);
            if (!inserted && miss < it->second.miss) it->second = c;
          }
        }
      }
      if (!hit.hit) continue;
      if (static_cast<int64_t>(hit.element) == b.inside_element) {
        Branch on = b;
        on.origin = b.origin + (hit.distance + kSurfaceOffset) * b.direction;
        on.length = b.length + hit.distance + kSurfaceOffset;
        on.t_far = options_.max_range_m;
        on.inside_element = -1;
        on.t_near = 0;
        next.push_back(on);
        continue;
      }
      if (b.interactions >= options_.max_interactions) continue;

      const Eigen::Vector3d x = b.origin + hit.distance * b.direction;
      const Eigen::Vector3d n = hit.normal.cast<double>();
      const HitResponse& h = responses[i];
      const std::complex<double> r = h.te * h.k.r_te + (1 - h.te) * h.k.r_tm;
      const std::complex<double> tr = h.te * h.k.t_te + (1 - h.te) * h.k.t_tm;
      const Construction& construction = surfaces_.construction(hit.construction);
      const double rho =
          construction.roughness_rms_m > 0
              ? RoughnessSpecularFactorFromCos(construction.roughness_rms_m, frequency_hz_, h.cos_i)
              : 1.0;
      const double length = b.length + hit.distance;
      const Eigen::Vector3d reflected = b.direction - 2 * b.direction.dot(n) * n;
      const PathReflection reflection{static_cast<int32_t>(hit.construction), h.incidence, h.te, r};
      const SurfaceHash surface(b.surfaces, hit.element, n, x);

      if (b.reflections < options_.max_bounces) {
        // Diffuse return toward the receiver, if it lies in front of the surface.
        const Eigen::Vector3d u = rx - x;
        const double d = u.norm();
        if (options_.diffuse && u.dot(n) > 0 && length + d <= max_length) {
          const Eigen::Vector3d u_hat = u / d;
          const double density =
              DirectiveLobeDensity(reflected.dot(u_hat), options_.diffuse_lobe_alpha);
          const double power = (1 - rho * rho) * density * beam_[b.launch].solid_angle_sr;
          const std::complex<double> coefficient = Times(b.factor, r);
          const double spread = wavelength_ / (4 * M_PI * d);
          const double relative = std::norm(coefficient) * power;
          if (relative > options_.min_relative_power * 1e-3 &&
              relative * spread * spread >= floor_at(length + d)) {
            RadarPath p;
            p.length_m = length + d;
            p.gain = coefficient * std::sqrt(power) * spread;
            p.bounces = b.reflections + 1;
            p.last_element = hit.element;
            p.last_class = hit.semantic_class;
            p.last_reflection = reflection;
            finish_path(p, b, -u_hat);
            Branch shadow;
            shadow.origin = x + kSurfaceOffset * n;
            shadow.direction = u_hat;
            shadow.t_far = d - 2 * kSurfaceOffset;
            shadow.interactions = b.interactions + 1;
            shadow.launch = b.launch;
            shadow.shadow_of = static_cast<int32_t>(pending.size());
            pending.push_back(p);
            next.push_back(shadow);
          }
        }
        // Coherent specular continuation.
        Branch child = b;
        child.factor = Times(b.factor, r) * rho;
        if (std::norm(child.factor) > options_.min_relative_power && length < max_length) {
          child.origin = x + kSurfaceOffset * n;
          child.direction = reflected;
          // Lengths run from x: the offset start is that far along the new direction already.
          child.length = length + kSurfaceOffset * n.dot(reflected);
          child.t_far = options_.max_range_m;
          child.reflections = b.reflections + 1;
          child.interactions = b.interactions + 1;
          child.element = hit.element;
          child.semantic_class = hit.semantic_class;
          child.reflection = reflection;
          child.inside_element = -1;
          child.t_near = 0;
          child.surfaces = surface.Mix(false);
          next.push_back(child);
        }
      }
      // Transmission through the thin construction, straight on.
      if (options_.transmission) {
        Branch child = through(b, hit, x, n, h.cos_i);
        child.factor = Times(b.factor, tr);
        child.t_far = options_.max_range_m;
        if (std::norm(child.factor) > options_.min_relative_power && length < max_length) {
          child.surfaces = surface.Mix(true);
          next.push_back(child);
        }
      }
    }
    wave.swap(next);
  }
  paths.reserve(received.size() + captures.size());
  for (int32_t i : received) paths.push_back(pending[i]);
  for (auto& [key, capture] : captures) paths.push_back(capture.path);
  if (stats != nullptr) stats->paths += paths.size();
  return paths;
}

}  // namespace millimap
