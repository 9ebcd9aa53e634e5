#pragma once
// The kinds of smoke field: uniform (also clear air, alpha = 0), axis-aligned boxes, and a
// descending ceiling hot layer. Each gives the optical depth of a segment in closed form.

#include <vector>

#include "sim/smoke/smoke_field.h"

namespace millimap {

// The same extinction everywhere (alpha = 0: clear air).
class UniformSmoke final : public SmokeField {
 public:
  explicit UniformSmoke(double extinction_per_m) : alpha_(extinction_per_m) {}
  double Extinction(const Eigen::Vector3d&, double) const override { return alpha_; }
  // tau = alpha |b - a|.
  double OpticalDepth(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double) const override {
    return alpha_ * (b - a).norm();
  }
  double MaxExtinction(double) const override { return alpha_; }
  void SegmentOpticalDepths(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                            double start, double step, int count, double time_s,
                            double* out) const override;
  std::string ToString() const override;

 private:
  double alpha_;
};

// Axis-aligned boxes of smoke; where boxes overlap their extinctions add.
class BoxSmoke final : public SmokeField {
 public:
  struct Box {
    Eigen::Vector3d min, max;  // m, corners
    double alpha;              // 1/m
  };
  explicit BoxSmoke(std::vector<Box> boxes);
  double Extinction(const Eigen::Vector3d& x, double time_s) const override;
  // tau = sum over boxes of alpha_box * (chord of the segment inside the box).
  double OpticalDepth(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      double time_s) const override;
  double MaxExtinction(double time_s) const override;
  // Sum of alpha over the boxes the part of the ray meets.
  double MaxExtinctionAlong(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                            double s_from, double s_to, double time_s) const override;
  // Clips the ray against each box once, then overlaps the interval with every segment.
  void SegmentOpticalDepths(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                            double start, double step, int count, double time_s,
                            double* out) const override;
  std::string ToString() const override;

  // Parameter interval [s0, s1] (s in [0, 1]) of segment a-b inside the box; false when empty.
  static bool ClipSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                          const Eigen::Vector3d& min, const Eigen::Vector3d& max, double* s0,
                          double* s1);
  // Length of the part of segment a-b inside the box [min, max] (slab clipping), m.
  static double ChordLength(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& min, const Eigen::Vector3d& max);

 private:
  std::vector<Box> boxes_;
  double max_alpha_ = 0;
};

// A ceiling hot layer: alpha(z, t) = alpha0 * S((z - z_i(t)) / w), with the logistic step
// S(u) = 1 / (1 + exp(-u)) and the interface z_i(t) = max(min_height, h0 - rate * t).
// S rises from 10 % to 90 % over 2 ln(9) w, so w = transition / (2 ln 9).
class HotLayerSmoke final : public SmokeField {
 public:
  explicit HotLayerSmoke(const HotLayerOptions& options);
  double Extinction(const Eigen::Vector3d& x, double time_s) const override;
  // Closed form: along the segment z changes linearly, and the integral of S is the softplus
  // ln(1 + e^u), so tau = alpha0 * L * w / dz * [softplus(u_b) - softplus(u_a)].
  double OpticalDepth(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      double time_s) const override;
  double MaxExtinction(double) const override { return alpha0_; }
  // alpha0 S(u) at the highest point of that part of the ray (S rises with z).
  double MaxExtinctionAlong(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                            double s_from, double s_to, double time_s) const override;
  // The same closed form with the softplus at each shared segment end computed once.
  void SegmentOpticalDepths(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                            double start, double step, int count, double time_s,
                            double* out) const override;
  std::string ToString() const override;

  // The interface height z_i(t), m.
  double InterfaceHeight(double time_s) const;

 private:
  HotLayerOptions options_;
  double alpha0_;
  double width_;  // w, m
};

}  // namespace millimap
