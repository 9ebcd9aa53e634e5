#pragma once
// A smoke field: the visible extinction coefficient alpha(x, t) [1/m] (at 550 nm, where
// visibility is defined; smoke_options.h), and the optical depth tau = integral of alpha ds along
// a segment, which each kind computes in closed form. Sensors scale it to their own wavelength:
// the lidar (sim/lidar) by soot's 905 nm extinction and lidar ratio (soot_optics.h), attenuating
// its beams by exp(-2 tau_905) and integrating the smoke's own echo (Hahner et al., ICCV 2021).

#include <Eigen/Core>
#include <memory>
#include <string>

#include "sim/smoke/smoke_options.h"

namespace millimap {

class SmokeField {
 public:
  virtual ~SmokeField() = default;

  // Visible extinction coefficient alpha at point `x` (m, scene frame) at time `time_s` (s), 1/m.
  virtual double Extinction(const Eigen::Vector3d& x, double time_s) const = 0;
  // Optical depth tau = integral from a to b of alpha ds (dimensionless), exact for each kind.
  virtual double OpticalDepth(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              double time_s) const = 0;
  // An upper bound on alpha anywhere at `time_s`, 1/m; 0 means clear air.
  virtual double MaxExtinction(double time_s) const = 0;
  bool IsClear(double time_s) const { return MaxExtinction(time_s) <= 0; }
  // An upper bound on alpha along origin + s direction for s in [s_from, s_to], 1/m. The
  // default is MaxExtinction; kinds override it with something tighter.
  virtual double MaxExtinctionAlong(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                    double s_from, double s_to, double time_s) const {
    (void)origin, (void)direction, (void)s_from, (void)s_to;
    return MaxExtinction(time_s);
  }

  // Optical depths of `count` consecutive segments of length `step` (m) along the ray
  // origin + s * direction (direction unit), starting at s = `start`:
  //   out[i] = tau(origin + (start + i step) d, origin + (start + (i + 1) step) d).
  // The default calls OpticalDepth per segment; kinds override it where they can do better.
  virtual void SegmentOpticalDepths(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                    double start, double step, int count, double time_s,
                                    double* out) const;

  virtual std::string ToString() const = 0;
};

// The field `options` describe; throws InputError with IsValid's message when they are invalid.
std::unique_ptr<SmokeField> CreateSmokeField(const SmokeOptions& options);

}  // namespace millimap
