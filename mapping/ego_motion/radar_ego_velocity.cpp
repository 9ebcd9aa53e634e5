#include "mapping/ego_motion/radar_ego_velocity.h"

#include <Eigen/Dense>

#include <cmath>

#include "sim/core/error.h"
#include "sim/core/random.h"

namespace millimap::mapping {
namespace {

struct Observation {
  Eigen::Vector2d u;  // (x, y) / |p|
  double v_r;         // measured radial velocity, m/s
};

// v - 2 v_max round(v / (2 v_max)): the wrapped residual in [-v_max, v_max].
double Wrap(double v, double v_max) {
  return v_max > 0 ? v - 2 * v_max * std::round(v / (2 * v_max)) : v;
}

double Residual(const Observation& o, const Eigen::Vector2d& v, double v_max) {
  return Wrap(o.v_r + o.u.dot(v), v_max);
}

std::vector<int> Inliers(const std::vector<Observation>& obs, const Eigen::Vector2d& v,
                         const EgoVelocityOptions& options) {
  std::vector<int> inliers;
  for (size_t i = 0; i < obs.size(); ++i) {
    if (std::abs(Residual(obs[i], v, options.max_unambiguous_velocity_mps)) <
        options.inlier_threshold_mps) {
      inliers.push_back(static_cast<int>(i));
    }
  }
  return inliers;
}

// Least squares over `inliers`, each measurement unwrapped to the image nearest `around`.
bool Fit(const std::vector<Observation>& obs, const std::vector<int>& inliers,
         const Eigen::Vector2d& around, double v_max, Eigen::Vector2d* v) {
  Eigen::Matrix2d ata = Eigen::Matrix2d::Zero();
  Eigen::Vector2d atb = Eigen::Vector2d::Zero();
  for (int i : inliers) {
    const Observation& o = obs[i];
    const double measured = -o.u.dot(around) + Residual(o, around, v_max);  // unwrapped v_r
    ata += o.u * o.u.transpose();
    atb += o.u * -measured;
  }
  if (std::abs(ata.determinant()) < 1e-9) return false;
  *v = ata.ldlt().solve(atb);
  return true;
}

}  // namespace

bool EgoVelocityOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& what) {
    if (error) *error = what;
    return false;
  };
  if (!(min_range_m >= 0)) return fail("key 'min_range_m': expected a range >= 0 m");
  if (!(max_azimuth_rad > 0 && max_azimuth_rad <= M_PI)) {
    return fail("key 'max_azimuth_rad': expected an angle in (0, pi]");
  }
  if (ransac_iterations < 1) return fail("key 'ransac_iterations': expected at least 1");
  if (!(inlier_threshold_mps > 0)) return fail("key 'inlier_threshold_mps': expected > 0 m/s");
  if (!(max_unambiguous_velocity_mps >= 0)) {
    return fail("key 'max_unambiguous_velocity_mps': expected >= 0 m/s (0: no wrap)");
  }
  if (min_inliers < 2) return fail("key 'min_inliers': expected at least 2");
  if (!(max_speed_mps >= 0)) return fail("key 'max_speed_mps': expected >= 0 m/s (0: no limit)");
  return true;
}

EgoVelocity EstimateEgoVelocity(const std::vector<RadarPoint>& points,
                                const EgoVelocityOptions& options, uint64_t seed,
                                const Eigen::Vector2d* prior) {
  std::string error;
  RequireInput(options.IsValid(&error), "ego-velocity options", error);
  std::vector<Observation> obs;
  for (const RadarPoint& p : points) {
    const double range = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (!(range >= options.min_range_m) || range == 0) continue;
    if (std::abs(std::atan2(p.y, p.x)) > options.max_azimuth_rad) continue;
    obs.push_back({Eigen::Vector2d(p.x, p.y) / range, p.velocity});
  }
  EgoVelocity result;
  result.points = static_cast<int>(obs.size());
  if (result.points < options.min_inliers) return result;

  const double v_max = options.max_unambiguous_velocity_mps;
  const int wraps = v_max > 0 ? 1 : 0;
  Random random(seed);
  std::vector<int> best;
  Eigen::Vector2d best_v = Eigen::Vector2d::Zero();
  double best_distance = 0;
  for (int it = 0; it < options.ransac_iterations; ++it) {
    const int i = random.UniformInt(0, result.points - 1);
    const int j = random.UniformInt(0, result.points - 1);
    if (i == j) continue;
    Eigen::Matrix2d a;
    a << obs[i].u.transpose(), obs[j].u.transpose();
    if (std::abs(a.determinant()) < 1e-3) continue;  // nearly the same direction
    for (int ki = -wraps; ki <= wraps; ++ki) {
      for (int kj = -wraps; kj <= wraps; ++kj) {
        const Eigen::Vector2d b(-(obs[i].v_r + 2 * v_max * ki), -(obs[j].v_r + 2 * v_max * kj));
        const Eigen::Vector2d v = a.inverse() * b;
        if (options.max_speed_mps > 0 && v.norm() > options.max_speed_mps) continue;
        const std::vector<int> inliers = Inliers(obs, v, options);
        const double distance = prior ? (v - *prior).norm() : v.norm();
        if (inliers.size() > best.size() ||
            (inliers.size() == best.size() && !best.empty() && distance < best_distance)) {
          best = inliers;
          best_v = v;
          best_distance = distance;
        }
      }
    }
  }
  if (static_cast<int>(best.size()) < options.min_inliers) return result;
  // Refine: fit the inliers, then fit again over the inliers of the fit.
  Eigen::Vector2d v = best_v;
  for (int pass = 0; pass < 2; ++pass) {
    if (!Fit(obs, best, v, v_max, &v)) return result;
    best = Inliers(obs, v, options);
    if (static_cast<int>(best.size()) < options.min_inliers) return result;
  }
  double sum_sq = 0;
  for (int i : best) sum_sq += std::pow(Residual(obs[i], v, v_max), 2);
  result.valid = true;
  result.velocity = v;
  result.inliers = static_cast<int>(best.size());
  result.residual_rms_mps = std::sqrt(sum_sq / best.size());
  return result;
}

}  // namespace millimap::mapping
