#include "mapping/localization/amcl_filter.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_map>
#include <unordered_set>

#include "sim/core/error.h"

namespace millimap::mapping {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A histogram bin of pf.c's kd-tree: floor(x / bin), floor(y / bin), floor(yaw / bin_yaw).
struct BinKey {
  int x = 0, y = 0, yaw = 0;
  int64_t Packed() const {
    // 21 bits a component: +-1e6 bins of 0.5 m is +-500 km.
    constexpr int64_t kOffset = 1 << 20, kMask = (1 << 21) - 1;
    return ((static_cast<int64_t>(x) + kOffset) & kMask) << 42 |
           ((static_cast<int64_t>(y) + kOffset) & kMask) << 21 |
           ((static_cast<int64_t>(yaw) + kOffset) & kMask);
  }
};

// Headings are wrapped (AngleDiff), so the yaw bins run from floor(-pi / bin) to YawBinMax;
// +pi itself falls in -pi's bin.
BinKey BinOf(const Pose2& p, const AmclOptions& o) {
  const double yaw = p.yaw >= kPi ? p.yaw - 2 * kPi : p.yaw;
  return {static_cast<int>(std::floor(p.x / o.bin_xy_m)),
          static_cast<int>(std::floor(p.y / o.bin_xy_m)),
          static_cast<int>(std::floor(yaw / o.bin_yaw_rad))};
}

int YawBinMin(const AmclOptions& o) { return static_cast<int>(std::floor(-kPi / o.bin_yaw_rad)); }
int YawBinMax(const AmclOptions& o) {
  return static_cast<int>(std::floor(std::nextafter(kPi, 0.0) / o.bin_yaw_rad));
}

// The yaw bin next to `yaw_bin` by `step` (-1, 0, 1), across the +-pi seam: the bins at the
// two ends of the range are neighbours.
int NeighbourYawBin(int yaw_bin, int step, const AmclOptions& o) {
  const int next = yaw_bin + step;
  if (next > YawBinMax(o)) return YawBinMin(o);
  if (next < YawBinMin(o)) return YawBinMax(o);
  return next;
}

Pose2 Compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw), s = std::sin(a.yaw);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, AngleDiff(a.yaw + b.yaw, 0.0)};
}

}  // namespace

bool AmclOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* what) {
    if (error != nullptr) *error = what;
    return false;
  };
  if (min_particles < 1) return fail("min_particles: expected at least 1");
  if (max_particles < min_particles) return fail("max_particles: expected >= min_particles");
  if (!(kld_err > 0 && kld_err < 1)) return fail("kld_err: expected a number in (0, 1)");
  if (!(kld_z > 0)) return fail("kld_z: expected a positive number");
  if (!(bin_xy_m > 0 && bin_yaw_rad > 0)) return fail("bin_xy_m, bin_yaw_rad: expected > 0");
  if (!(update_min_d >= 0 && update_min_a >= 0)) {
    return fail("update_min_d, update_min_a: expected >= 0");
  }
  if (resample_interval < 1) return fail("resample_interval: expected at least 1");
  if (!(recovery_alpha_slow >= 0 && recovery_alpha_fast >= 0)) {
    return fail("recovery_alpha_slow, recovery_alpha_fast: expected >= 0");
  }
  return motion.IsValid(error);
}

int KldParticleLimit(int k, const AmclOptions& o) {
  if (k <= 1) return o.max_particles;
  const double b = 2.0 / (9.0 * (k - 1));
  const double x = 1.0 - b + std::sqrt(b) * o.kld_z;
  const double n = std::ceil((k - 1) / (2 * o.kld_err) * x * x * x);
  return static_cast<int>(std::clamp(n, static_cast<double>(o.min_particles),
                                     static_cast<double>(o.max_particles)));
}

AmclFilter::AmclFilter(const LikelihoodField& field, const AmclOptions& options, uint64_t seed)
    : field_(field), options_(options), rng_(seed) {
  std::string error;
  RequireInput(options.IsValid(&error), "amcl options", error);
}

void AmclFilter::Initialize(const Pose2& mean, const Eigen::Vector3d& sigma) {
  particles_.assign(static_cast<size_t>(options_.max_particles), Particle{});
  const double w = 1.0 / static_cast<double>(particles_.size());
  for (Particle& p : particles_) {
    p.pose.x = rng_.Normal(mean.x, sigma.x());
    p.pose.y = rng_.Normal(mean.y, sigma.y());
    p.pose.yaw = AngleDiff(rng_.Normal(mean.yaw, sigma.z()), 0.0);
    p.weight = w;
  }
  has_odometry_ = false;
  updates_ = 0;
  w_slow_ = w_fast_ = 0;
  UpdateEstimate();
}

bool AmclFilter::Update(const Pose2& odometry, const RangeScan& scan) {
  RequireInput(!particles_.empty(), "amcl", "Update before Initialize");
  latest_odometry_ = odometry;
  if (has_odometry_) {
    const bool moved =
        std::abs(odometry.x - last_odometry_.x) > options_.update_min_d ||
        std::abs(odometry.y - last_odometry_.y) > options_.update_min_d ||
        std::abs(AngleDiff(odometry.yaw, last_odometry_.yaw)) > options_.update_min_a;
    if (!moved) return false;
    const OdometryMotion motion = DecomposeOdometry(last_odometry_, odometry);
    for (Particle& p : particles_) {
      p.pose = SampleOdometryMotion(p.pose, motion, options_.motion, rng_);
    }
  }
  // The first scan updates without motion (amcl_node: the filter's first laser message).
  has_odometry_ = true;
  last_odometry_ = odometry;
  Weigh(scan);
  ++updates_;
  if (updates_ % options_.resample_interval == 0) Resample();
  UpdateEstimate();
  return true;
}

void AmclFilter::Weigh(const RangeScan& scan) {
  double total = 0;
  for (Particle& p : particles_) {
    p.weight *= field_.ScanWeight(scan, Compose(p.pose, options_.sensor_in_body));
    total += p.weight;
  }
  const double n = static_cast<double>(particles_.size());
  if (!(total > 0)) {
    for (Particle& p : particles_) p.weight = 1.0 / n;
    return;
  }
  // pf.c pf_update_sensor: the short- and long-term averages of the mean weight.
  const double w_avg = total / n;
  w_slow_ = w_slow_ == 0 ? w_avg : w_slow_ + options_.recovery_alpha_slow * (w_avg - w_slow_);
  w_fast_ = w_fast_ == 0 ? w_avg : w_fast_ + options_.recovery_alpha_fast * (w_avg - w_fast_);
  for (Particle& p : particles_) p.weight /= total;
}

Pose2 AmclFilter::RandomFreePose() {
  const std::vector<Eigen::Vector2d>& free = field_.free_cells();
  const Eigen::Vector2d& c =
      free[static_cast<size_t>(rng_.UniformInt(0, static_cast<int>(free.size()) - 1))];
  return {c.x(), c.y(), rng_.Uniform(-kPi, kPi)};
}

void AmclFilter::Resample() {
  // pf.c pf_update_resample.
  double w_diff = w_slow_ > 0 ? 1.0 - w_fast_ / w_slow_ : 0.0;
  if (w_diff < 0) w_diff = 0;
  std::vector<double> cumulative(particles_.size() + 1, 0.0);
  for (size_t i = 0; i < particles_.size(); ++i) {
    cumulative[i + 1] = cumulative[i] + particles_[i].weight;
  }
  std::vector<Particle> drawn;
  drawn.reserve(particles_.size());
  std::unordered_set<int64_t> bins;
  while (drawn.size() < static_cast<size_t>(options_.max_particles)) {
    Particle p;
    if (rng_.Uniform() < w_diff) {
      p.pose = RandomFreePose();
    } else {
      const double r = rng_.Uniform() * cumulative.back();
      const auto it = std::upper_bound(cumulative.begin() + 1, cumulative.end(), r);
      const size_t i = std::min(particles_.size() - 1,
                                static_cast<size_t>(it - cumulative.begin() - 1));
      p.pose = particles_[i].pose;
    }
    p.weight = 1.0;
    drawn.push_back(p);
    bins.insert(BinOf(p.pose, options_).Packed());
    if (drawn.size() >
        static_cast<size_t>(KldParticleLimit(static_cast<int>(bins.size()), options_))) {
      break;
    }
  }
  if (w_diff > 0) w_slow_ = w_fast_ = 0;
  const double w = 1.0 / static_cast<double>(drawn.size());
  for (Particle& p : drawn) p.weight = w;
  particles_ = std::move(drawn);
}

Pose2 AmclFilter::Estimate() const {
  if (!has_odometry_) return estimate_;
  // The odometry's motion since the last update, in the body frame of that update.
  const double dx = latest_odometry_.x - last_odometry_.x;
  const double dy = latest_odometry_.y - last_odometry_.y;
  const double c0 = std::cos(last_odometry_.yaw), s0 = std::sin(last_odometry_.yaw);
  const Pose2 motion{c0 * dx + s0 * dy, -s0 * dx + c0 * dy,
                     AngleDiff(latest_odometry_.yaw, last_odometry_.yaw)};
  return Compose(estimate_, motion);
}

void AmclFilter::UpdateEstimate() {
  // pf.c pf_cluster_stats: clusters are connected groups of occupied bins (26-neighbourhood);
  // each cluster's mean is weighted, its heading the angle of the mean (cos, sin). pf.c never
  // wraps a sample's heading, so a cloud is never cut at +-pi; ours are wrapped, so the yaw
  // bins' neighbourhood wraps too (else a cloud heading -x splits into two halves and the
  // estimate is one half's mean, 0.2 rad off with amcl's initial spread).
  struct Bin {
    double weight = 0, x = 0, y = 0, c = 0, s = 0;
    BinKey key;
    int cluster = -1;
  };
  std::unordered_map<int64_t, Bin> bins;
  std::vector<int64_t> order;  // first appearance, so the result does not depend on hashing
  for (const Particle& p : particles_) {
    const BinKey key = BinOf(p.pose, options_);
    const int64_t packed = key.Packed();
    auto [it, inserted] = bins.try_emplace(packed);
    if (inserted) {
      it->second.key = key;
      order.push_back(packed);
    }
    Bin& b = it->second;
    b.weight += p.weight;
    b.x += p.weight * p.pose.x;
    b.y += p.weight * p.pose.y;
    b.c += p.weight * std::cos(p.pose.yaw);
    b.s += p.weight * std::sin(p.pose.yaw);
  }
  double best_weight = -1;
  Bin best;
  int clusters = 0;
  for (const int64_t start : order) {
    if (bins[start].cluster >= 0) continue;
    Bin sum;
    std::deque<int64_t> queue{start};
    bins[start].cluster = clusters;
    while (!queue.empty()) {
      const Bin& b = bins[queue.front()];
      queue.pop_front();
      sum.weight += b.weight;
      sum.x += b.x;
      sum.y += b.y;
      sum.c += b.c;
      sum.s += b.s;
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          for (int da = -1; da <= 1; ++da) {
            const int64_t next =
                BinKey{b.key.x + dx, b.key.y + dy, NeighbourYawBin(b.key.yaw, da, options_)}
                    .Packed();
            const auto it = bins.find(next);
            if (it == bins.end() || it->second.cluster >= 0) continue;
            it->second.cluster = clusters;
            queue.push_back(next);
          }
        }
      }
    }
    ++clusters;
    if (sum.weight > best_weight) {
      best_weight = sum.weight;
      best = sum;
    }
  }
  if (best.weight > 0) {
    estimate_ = {best.x / best.weight, best.y / best.weight, std::atan2(best.s, best.c)};
  }
}

}  // namespace millimap::mapping
