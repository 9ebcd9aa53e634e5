#pragma once
// The radio response of a Construction (a stack of ITU-R P.2040 layers,
// sim/scene/model/construction.h): its reflection and transmission coefficients at a frequency,
// incidence angle and polarisation, by the transfer-matrix method of layered_slab.h (conventions
// there).
//
// For the radar, which needs R at every frequency of a 77-81 GHz chirp for every hit,
// ConstructionResponse evaluates each layer's permittivity (the costly pow() of the P.2040 fit)
// once per frequency of a fixed grid; a query then costs one complex sqrt and one complex exp
// per layer and frequency, and allocates nothing when the output vector is reused.

#include <complex>
#include <string>
#include <vector>

#include "sim/materials/layered_slab.h"
#include "sim/scene/model/construction.h"

namespace millimap {

// The construction's layers with their permittivities at `frequency_hz`. InputError naming the
// construction and layer when a material is unknown or not valid at that frequency.
std::vector<Layer> LayersAt(const Construction& construction, double frequency_hz);

// R and T of `construction` (between air half-spaces) at one frequency. Same errors as LayersAt.
SlabCoefficients ConstructionCoefficients(const Construction& construction, double frequency_hz,
                                          double incidence_rad, Polarization polarization);

// A construction's response precomputed on a frequency grid (e.g. the chirp's sample
// frequencies). Immutable after construction; safe to query from many threads.
class ConstructionResponse {
 public:
  // InputError naming the construction and layer when a material is unknown or not valid at
  // one of the frequencies; the grid must not be empty.
  ConstructionResponse(const Construction& construction, std::vector<double> frequencies_hz);

  const std::string& name() const { return name_; }
  const std::vector<double>& frequencies_hz() const { return frequencies_hz_; }
  size_t num_frequencies() const { return frequencies_hz_.size(); }
  size_t num_layers() const { return thickness_m_.size(); }

  // Coefficients at grid frequency index `k`.
  SlabCoefficients At(size_t k, double incidence_rad, Polarization polarization) const;
  // R at every grid frequency; `out` is resized to num_frequencies().
  void Reflection(double incidence_rad, Polarization polarization,
                  std::vector<std::complex<double>>* out) const;
  // R and T at every grid frequency; `out` is resized to num_frequencies().
  void Coefficients(double incidence_rad, Polarization polarization,
                    std::vector<SlabCoefficients>* out) const;

 private:
  std::string name_;
  std::vector<double> frequencies_hz_;
  std::vector<double> thickness_m_;     // per layer
  std::vector<Layer> layers_by_freq_;   // [k * num_layers + l]: layer l at frequency k
};

// Frequencies of a linear sweep: `count` points from `start_hz` to `stop_hz` inclusive
// (count 1 gives start_hz), e.g. the 77-81 GHz chirp's sample frequencies.
std::vector<double> LinearFrequencyGrid(double start_hz, double stop_hz, size_t count);

// Amplitude factor of the specular reflection off a surface with Gaussian height deviations of
// rms `roughness_rms_m` (Construction::roughness_rms_m): rho = exp(-2 (k sigma cos theta)^2),
// the mean of exp(j 2 k h cos theta) over the heights h (Beckmann and Spizzichino 1963; Ament
// 1953). rho^2 = exp(-g) with the Rayleigh roughness parameter g = (2 k sigma cos theta)^2. The
// power taken from the specular direction goes into the diffuse lobe.
double RoughnessSpecularFactor(double roughness_rms_m, double frequency_hz, double incidence_rad);
// The same from cos theta (the path tracer has it, and so saves a cosine per hit).
double RoughnessSpecularFactorFromCos(double roughness_rms_m, double frequency_hz,
                                      double cos_incidence);

}  // namespace millimap
