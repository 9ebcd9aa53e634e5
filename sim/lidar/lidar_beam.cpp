#include "sim/core/error.h"
#include "sim/lidar/lidar_beam.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace millimap {

const char* ToString(LidarReturnKind kind) {
  switch (kind) {
    case LidarReturnKind::kNone:
      return "none";
    case LidarReturnKind::kSurface:
      return "surface";
    case LidarReturnKind::kSmoke:
      return "smoke";
  }
  return "unknown";
}

std::string BeamReturn::ToString() const {
  std::ostringstream s;
  s << millimap::ToString(kind) << " at " << range_m << " m (q " << power << ", intensity "
    << intensity << ", hard " << hard_power << ", soft " << soft_power << " at " << soft_range_m
    << " m)";
  return s.str();
}

BeamModel::BeamModel(const LidarConfig& config) : config_(config) {
  std::string error;
  if (!config.IsValid(&error)) ThrowInputError("BeamModel", error);
  threshold_ = config.ReceiverThreshold();
  soot_ = SootOpticsAt(config.wavelength_nm);
  pulse_length_ = config.PulseRangeLength();
  // A whole number M of bins per pulse length, so the pulse phasors repeat every M bins.
  window_bins_ = std::max(2, static_cast<int>(std::lround(pulse_length_ / config.soft_step_m)));
  step_ = pulse_length_ / window_bins_;
  phasors_.resize(window_bins_);
  for (int m = 0; m < window_bins_; ++m)
    phasors_[m] = std::polar(1.0, 2.0 * M_PI * m / window_bins_);
  // Per-bin constants of the smoke-echo integral: xi(r_j) and 1 / r_j^2 at the bin centres.
  const int max_bins = static_cast<int>(std::ceil(config.max_range_m / step_)) + 1;
  overlap_.resize(max_bins);
  inverse_r2_.resize(max_bins);
  for (int j = 0; j < max_bins; ++j) {
    const double r = config.overlap_start_m + (j + 0.5) * step_;
    overlap_[j] = Overlap(r);
    inverse_r2_[j] = 1.0 / (r * r);
  }
}

double BeamModel::Overlap(double range_m) const {
  // Crossover function xi(r) (Hahner et al.): linear between the start and full overlap.
  const double a = config_.overlap_start_m, b = config_.overlap_full_m;
  if (range_m <= a) return 0.0;
  if (range_m >= b) return 1.0;
  return (range_m - a) / (b - a);
}

double BeamModel::SurfacePower(const BeamSurface& surface, double optical_depth,
                               double two_way_transmission) const {
  // Hard target (Hahner et al.): beta0 = rho cos(theta) / pi for a Lambertian surface, echo
  // q_hard = xi(R0) beta0 exp(-2 tau(R0)) / R0^2, times T^2 of any glass crossed on the way.
  const double r = surface.range_m;
  return Overlap(r) * surface.reflectance * surface.cos_incidence / M_PI *
         std::exp(-2.0 * optical_depth) * two_way_transmission / (r * r);
}

BeamReturn BeamModel::Evaluate(const BeamSurface* surfaces, int count, const SmokeField& smoke,
                               const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                               double time_s) const {
  const bool clear = smoke.IsClear(time_s);
  double tau = 0, previous = 0, two_way = 1, best_hard = 0, end = config_.max_range_m;
  int best = -1, used = 0;
  for (int i = 0; i < count; ++i) {
    const BeamSurface& s = surfaces[i];
    if (s.range_m > config_.max_range_m) break;
    // One-way optical depth to the surface at the lidar's wavelength, segment by segment.
    if (!clear) {
      tau += soot_.extinction_per_visible *
             smoke.OpticalDepth(origin + previous * direction, origin + s.range_m * direction,
                                time_s);
    }
    previous = s.range_m;
    const double q = SurfacePower(s, tau, two_way);
    if (q > best_hard) {
      best_hard = q;
      best = used;
    }
    ++used;
    // The rest of the beam continues with its power scaled by T, and the echo from beyond comes
    // back through the same pane: T^2.
    two_way *= s.transmittance * s.transmittance;
    if (s.transmittance <= 0 || used >= config_.max_surface_layers) {
      end = s.range_m;
      break;
    }
  }

  BeamReturn result;
  result.hard_power = best_hard;
  if (!clear) {
    const SoftPeak soft = SmokeEcho(surfaces, used, end, smoke, origin, direction, time_s,
                                    std::max(threshold_, best_hard));
    result.soft_power = soft.power;
    result.soft_range_m = soft.reported_range_m;
  }
  // Strongest return wins (Hahner et al.: the point moves to the soft-peak range when the smoke
  // echo exceeds the attenuated hard echo); nothing when neither clears the threshold.
  if (result.soft_power > best_hard && result.soft_power >= threshold_) {
    result.kind = LidarReturnKind::kSmoke;
    result.range_m = result.soft_range_m;
    result.power = result.soft_power;
  } else if (best >= 0 && best_hard >= threshold_) {
    result.kind = LidarReturnKind::kSurface;
    result.range_m = surfaces[best].range_m;
    result.power = best_hard;
    result.surface = best;
  }
  // Apparent reflectance: the rho cos(theta) a clear-air Lambertian target at the reported
  // range would need to give this echo.
  result.intensity = result.power * M_PI * result.range_m * result.range_m;
  return result;
}

BeamModel::SoftPeak BeamModel::SmokeEcho(const BeamSurface* surfaces, int surface_count,
                                         double end_m, const SmokeField& smoke,
                                         const Eigen::Vector3d& origin,
                                         const Eigen::Vector3d& direction, double time_s,
                                         double needed) const {
  SoftPeak peak;
  const double r0 = config_.overlap_start_m;  // xi = 0 before: no echo from there
  const int bins = static_cast<int>(std::floor((end_m - r0) / step_));
  if (bins <= 0) return peak;
  const int m_bins = window_bins_;
  const double dr = step_;
  // Bound on one later bin's echo beta dr <= (beta / alpha_vis) alpha_vis,max dr, for stopping
  // early; alpha_vis,max over the rest of the beam, renewed at every chunk of M bins.
  double max_bin_echo = 0.0;

  // Discretised soft-target integral (Hahner et al.): bin j, centre r_j = r0 + (j + 1/2) dr, holds
  //   f_j = beta_j dr xi(r_j) T^2(r_j) exp(-2 tau(r_j)) / r_j^2, with beta_j dr = k tau_bin_j
  // (tau_bin the bin's visible optical depth, k = beta / alpha_vis; tau at 905 nm, soot_optics.h),
  // and q_soft at R_k = r_k is the pulse-weighted window sum
  //   q_k = sum_{m=0}^{M-1} f_{k-m} sin^2(pi m / M)
  //       = 1/2 [ sum f_{k-m} - Re( e^{i 2 pi k/M} sum f_j e^{-i 2 pi j/M} ) ],
  // kept as two running sums over the last M bins (a sliding DFT), O(1) per bin.
  // The loop stops generating bins once all later ones together can change no q by more than
  // kTruncation of the level that matters (the threshold, the hard echo or the peak so far), and
  // stops altogether once no later q can reach that level.
  constexpr double kTruncation = 1e-3;
  thread_local std::vector<double> window, segment;
  window.assign(m_bins, 0.0);
  segment.resize(m_bins);
  const double scale = soot_.extinction_per_visible;  // alpha(905 nm) / alpha(550 nm)
  const double backscatter = soot_.BackscatterPerVisibleExtinction();
  double tau = scale * smoke.OpticalDepth(origin, origin + r0 * direction, time_s);
  double attenuation = std::exp(-2.0 * tau);  // exp(-2 tau) at the start of the bin
  double two_way = 1.0, sum = 0.0;
  // exp(-t), exp(-2 t) of the last segment, t = scale * seg its optical depth at the lidar's
  // wavelength (seg: the visible one).
  double last_seg = -1.0, half = 1.0, full = 1.0;
  std::complex<double> z(0.0, 0.0);
  int next_surface = 0, best_bin = -1, generated = bins;
  for (int k = 0; k < generated + m_bins; ++k) {
    const int slot = k % m_bins;
    double f = 0.0, future_bound = 0.0;
    if (k < generated) {
      if (slot == 0) {
        smoke.SegmentOpticalDepths(origin, direction, r0 + k * dr, dr, std::min(m_bins, bins - k),
                                   time_s, segment.data());
        max_bin_echo = backscatter * dr *
                       smoke.MaxExtinctionAlong(origin, direction, r0 + k * dr, end_m, time_s);
      }
      const double r = r0 + (k + 0.5) * dr;
      while (next_surface < surface_count && surfaces[next_surface].range_m < r) {
        const double t = surfaces[next_surface++].transmittance;
        two_way *= t * t;
      }
      const double seg = segment[slot];
      if (seg != last_seg) {  // uniform smoke repeats the same segment depth: reuse the exps
        last_seg = seg;
        half = std::exp(-scale * seg);
        full = half * half;
      }
      // exp(-2 tau) at the bin centre is the start value times exp(-t).
      f = backscatter * seg * overlap_[k] * two_way * attenuation * half * inverse_r2_[k];
      attenuation *= full;
      // No later bin can give more than max_bin_echo T^2 e^{-2 tau} / r^2.
      future_bound = m_bins * max_bin_echo * two_way * attenuation * inverse_r2_[k];
      if (future_bound < kTruncation * std::max(needed, peak.power)) {
        generated = k + 1;
        future_bound = 0.0;
      }
    }
    const double old = window[slot];  // f_{k-M}, 0 while k < M
    window[slot] = f;
    sum += f - old;
    z += (f - old) * std::conj(phasors_[slot]);
    const double q = 0.5 * (sum - (phasors_[slot] * z).real());
    if (q > peak.power) {
      peak.power = q;
      best_bin = k;
    }
    // Every later q is at most (sum of the bins still in the window) + future_bound.
    if (sum + future_bound < std::max(needed, peak.power)) break;
  }
  if (best_bin >= 0) {
    // The receiver reports the peak time minus the half pulse it is calibrated for.
    peak.reported_range_m = std::max(0.0, r0 + (best_bin + 0.5) * dr - 0.5 * pulse_length_);
  }
  return peak;
}

}  // namespace millimap
