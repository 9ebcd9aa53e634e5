#include "sim/radar/tracer/surface_response.h"

#include <algorithm>
#include <cmath>

#include "sim/materials/construction_response.h"

namespace millimap {

SurfaceResponseTable::SurfaceResponseTable(const std::vector<std::string>& construction_names,
                                           const ConstructionLibrary& library, double frequency_hz,
                                           int samples)
    : samples_(std::max(samples, 2)) {
  for (const std::string& name : construction_names) {
    const Construction& c = library.Require(name, "scene");
    constructions_.push_back(&c);
    for (int i = 0; i < samples_; ++i) {
      const double theta = 0.5 * M_PI * i / (samples_ - 1);
      const SlabCoefficients te =
          ConstructionCoefficients(c, frequency_hz, theta, Polarization::kTE);
      const SlabCoefficients tm =
          ConstructionCoefficients(c, frequency_hz, theta, Polarization::kTM);
      table_.push_back({te.reflection, tm.reflection, te.transmission, tm.transmission});
      max_transmission2_ =
          std::max({max_transmission2_, std::norm(te.transmission), std::norm(tm.transmission)});
    }
  }
}

SurfaceCoefficients SurfaceResponseTable::At(uint16_t index, double incidence_rad) const {
  const double x = std::clamp(incidence_rad, 0.0, 0.5 * M_PI) / (0.5 * M_PI) * (samples_ - 1);
  const int i = std::min(static_cast<int>(x), samples_ - 2);
  const double w = x - i;
  const SurfaceCoefficients& a = table_[static_cast<size_t>(index) * samples_ + i];
  const SurfaceCoefficients& b = table_[static_cast<size_t>(index) * samples_ + i + 1];
  return {(1 - w) * a.r_te + w * b.r_te, (1 - w) * a.r_tm + w * b.r_tm,
          (1 - w) * a.t_te + w * b.t_te, (1 - w) * a.t_tm + w * b.t_tm};
}

}  // namespace millimap
