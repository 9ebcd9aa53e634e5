#include "sim/smoke/smoke_fields.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/core/error.h"

namespace millimap {

void SmokeField::SegmentOpticalDepths(const Eigen::Vector3d& origin,
                                      const Eigen::Vector3d& direction, double start, double step,
                                      int count, double time_s, double* out) const {
  Eigen::Vector3d a = origin + start * direction;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d b = origin + (start + (i + 1) * step) * direction;
    out[i] = OpticalDepth(a, b, time_s);
    a = b;
  }
}

std::unique_ptr<SmokeField> CreateSmokeField(const SmokeOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) throw InputError("smoke: " + error);
  switch (options.kind) {
    case SmokeOptions::Kind::kClear:
      return std::make_unique<UniformSmoke>(0.0);
    case SmokeOptions::Kind::kUniform:
      return std::make_unique<UniformSmoke>(options.uniform.Extinction());
    case SmokeOptions::Kind::kBoxes: {
      std::vector<BoxSmoke::Box> boxes;
      for (const SmokeBoxOptions& b : options.boxes) {
        boxes.push_back({b.center - 0.5 * b.size, b.center + 0.5 * b.size, b.density.Extinction()});
      }
      return std::make_unique<BoxSmoke>(std::move(boxes));
    }
    case SmokeOptions::Kind::kHotLayer:
      return std::make_unique<HotLayerSmoke>(options.hot_layer);
  }
  throw InputError("smoke: unknown kind");
}

// ---- uniform

void UniformSmoke::SegmentOpticalDepths(const Eigen::Vector3d&, const Eigen::Vector3d&, double,
                                        double step, int count, double, double* out) const {
  std::fill(out, out + count, alpha_ * step);
}

std::string UniformSmoke::ToString() const {
  std::ostringstream s;
  s << "UniformSmoke(alpha " << alpha_ << " /m, visibility " << VisibilityFromExtinction(alpha_)
    << " m)";
  return s.str();
}

// ---- boxes

BoxSmoke::BoxSmoke(std::vector<Box> boxes) : boxes_(std::move(boxes)) {
  // Overlapping boxes add, so the sum bounds alpha everywhere.
  for (const Box& b : boxes_) max_alpha_ += b.alpha;
}

double BoxSmoke::Extinction(const Eigen::Vector3d& x, double) const {
  double alpha = 0;
  for (const Box& b : boxes_) {
    if ((x.array() >= b.min.array()).all() && (x.array() <= b.max.array()).all()) alpha += b.alpha;
  }
  return alpha;
}

bool BoxSmoke::ClipSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                           const Eigen::Vector3d& min, const Eigen::Vector3d& max, double* s0,
                           double* s1) {
  // Slab method (Kay & Kajiya 1986): intersect the parameter intervals s in [0, 1] where the
  // segment a + s (b - a) lies between each pair of planes.
  const Eigen::Vector3d d = b - a;
  *s0 = 0;
  *s1 = 1;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0) {
      if (a[i] < min[i] || a[i] > max[i]) return false;
      continue;
    }
    double t0 = (min[i] - a[i]) / d[i];
    double t1 = (max[i] - a[i]) / d[i];
    if (t0 > t1) std::swap(t0, t1);
    *s0 = std::max(*s0, t0);
    *s1 = std::min(*s1, t1);
    if (*s1 <= *s0) return false;
  }
  return true;
}

double BoxSmoke::ChordLength(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  double s0 = 0, s1 = 0;
  return ClipSegment(a, b, min, max, &s0, &s1) ? (s1 - s0) * (b - a).norm() : 0.0;
}

void BoxSmoke::SegmentOpticalDepths(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                    double start, double step, int count, double,
                                    double* out) const {
  std::fill(out, out + count, 0.0);
  const double length = count * step;
  const Eigen::Vector3d a = origin + start * direction;
  const Eigen::Vector3d b = origin + (start + length) * direction;
  for (const Box& box : boxes_) {
    double s0 = 0, s1 = 0;
    if (!ClipSegment(a, b, box.min, box.max, &s0, &s1)) continue;
    // Inside the box for ray distances [start + s0 L, start + s1 L]: each segment gets alpha
    // times its overlap with that interval.
    const double in = s0 * length, out_of = s1 * length;  // relative to start
    const int first = std::max(0, static_cast<int>(std::floor(in / step)));
    const int last = std::min(count - 1, static_cast<int>(std::floor(out_of / step)));
    for (int i = first; i <= last; ++i) {
      const double overlap = std::min(out_of, (i + 1) * step) - std::max(in, i * step);
      if (overlap > 0) out[i] += box.alpha * overlap;
    }
  }
}

double BoxSmoke::OpticalDepth(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double) const {
  double tau = 0;
  for (const Box& box : boxes_) tau += box.alpha * ChordLength(a, b, box.min, box.max);
  return tau;
}

double BoxSmoke::MaxExtinction(double) const { return max_alpha_; }

double BoxSmoke::MaxExtinctionAlong(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                    double s_from, double s_to, double) const {
  const Eigen::Vector3d a = origin + s_from * direction, b = origin + s_to * direction;
  double alpha = 0;
  for (const Box& box : boxes_) {
    double s0 = 0, s1 = 0;
    if (ClipSegment(a, b, box.min, box.max, &s0, &s1)) alpha += box.alpha;
  }
  return alpha;
}

std::string BoxSmoke::ToString() const {
  std::ostringstream s;
  s << "BoxSmoke(" << boxes_.size() << " boxes, max alpha " << max_alpha_ << " /m)";
  return s.str();
}

// ---- hot layer

HotLayerSmoke::HotLayerSmoke(const HotLayerOptions& options)
    : options_(options),
      alpha0_(options.density.Extinction()),
      width_(options.transition_m / (2.0 * std::log(9.0))) {}

double HotLayerSmoke::InterfaceHeight(double time_s) const {
  return std::max(options_.min_height_m,
                  options_.initial_height_m - options_.descent_rate_m_per_s * time_s);
}

static double Logistic(double u) { return 1.0 / (1.0 + std::exp(-u)); }
// softplus(u) = ln(1 + e^u), written so it neither overflows nor loses digits.
static double Softplus(double u) { return std::max(u, 0.0) + std::log1p(std::exp(-std::abs(u))); }

double HotLayerSmoke::Extinction(const Eigen::Vector3d& x, double time_s) const {
  return alpha0_ * Logistic((x.z() - InterfaceHeight(time_s)) / width_);
}

double HotLayerSmoke::OpticalDepth(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   double time_s) const {
  const double length = (b - a).norm();
  const double zi = InterfaceHeight(time_s);
  const double ua = (a.z() - zi) / width_;
  const double ub = (b.z() - zi) / width_;
  // Along the segment u runs linearly from ua to ub, so
  //   tau = alpha0 L / (ub - ua) * integral_ua^ub S(u) du = alpha0 L (sp(ub) - sp(ua)) / (ub - ua).
  // For a nearly level segment the difference quotient loses digits; there the midpoint rule is
  // exact to O((ub - ua)^2) relative.
  if (std::abs(ub - ua) < 1e-4) return alpha0_ * length * Logistic(0.5 * (ua + ub));
  return alpha0_ * length * (Softplus(ub) - Softplus(ua)) / (ub - ua);
}

double HotLayerSmoke::MaxExtinctionAlong(const Eigen::Vector3d& origin,
                                         const Eigen::Vector3d& direction, double s_from,
                                         double s_to, double time_s) const {
  const double z = std::max(origin.z() + s_from * direction.z(), origin.z() + s_to * direction.z());
  return alpha0_ * Logistic((z - InterfaceHeight(time_s)) / width_);
}

void HotLayerSmoke::SegmentOpticalDepths(const Eigen::Vector3d& origin,
                                         const Eigen::Vector3d& direction, double start,
                                         double step, int count, double time_s, double* out) const {
  const double zi = InterfaceHeight(time_s);
  // u changes by du = step d.z / w per segment; a level ray falls back to the midpoint rule
  // exactly as OpticalDepth does.
  const double du = step * direction.z() / width_;
  double u = (origin.z() + start * direction.z() - zi) / width_;
  if (std::abs(du) < 1e-4) {
    for (int i = 0; i < count; ++i, u += du) out[i] = alpha0_ * step * Logistic(u + 0.5 * du);
    return;
  }
  double sp = Softplus(u);
  for (int i = 0; i < count; ++i) {
    const double u_next = (origin.z() + (start + (i + 1) * step) * direction.z() - zi) / width_;
    const double sp_next = Softplus(u_next);
    out[i] = alpha0_ * step * (sp_next - sp) / (u_next - u);
    u = u_next;
    sp = sp_next;
  }
}

std::string HotLayerSmoke::ToString() const {
  std::ostringstream s;
  s << "HotLayerSmoke(alpha " << alpha0_ << " /m above " << options_.initial_height_m
    << " m, descending " << options_.descent_rate_m_per_s << " m/s to " << options_.min_height_m
    << " m, transition " << options_.transition_m << " m)";
  return s.str();
}

}  // namespace millimap
