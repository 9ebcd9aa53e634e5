#include "sim/materials/construction_response.h"

#include <cmath>

#include "sim/core/error.h"
#include "sim/core/physical_constants.h"
#include "sim/materials/itu_material.h"

namespace millimap {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string LayerWhere(const Construction& construction, size_t index) {
  return "construction '" + construction.name + "' layer " + std::to_string(index + 1);
}

}  // namespace

std::vector<Layer> LayersAt(const Construction& construction, double frequency_hz) {
  std::vector<Layer> layers;
  layers.reserve(construction.layers.size());
  for (size_t i = 0; i < construction.layers.size(); ++i) {
    const MaterialLayer& layer = construction.layers[i];
    layers.push_back({RelativePermittivity(layer.material, frequency_hz,
                                           LayerWhere(construction, i)),
                      layer.thickness_m});
  }
  return layers;
}

SlabCoefficients ConstructionCoefficients(const Construction& construction, double frequency_hz,
                                          double incidence_rad, Polarization polarization) {
  return LayeredSlabCoefficients(LayersAt(construction, frequency_hz), frequency_hz,
                                 incidence_rad, polarization);
}

ConstructionResponse::ConstructionResponse(const Construction& construction,
                                           std::vector<double> frequencies_hz)
    : name_(construction.name), frequencies_hz_(std::move(frequencies_hz)) {
  RequireInput(!frequencies_hz_.empty(), "construction '" + name_ + "'",
               "needs at least one frequency to evaluate its response");
  for (const MaterialLayer& layer : construction.layers) thickness_m_.push_back(layer.thickness_m);
  // Look each material up once, check it over the whole grid, then evaluate the fit.
  std::vector<const ItuMaterial*> materials;
  for (size_t i = 0; i < construction.layers.size(); ++i) {
    const ItuMaterial& m =
        RequireItuMaterial(construction.layers[i].material, LayerWhere(construction, i));
    for (double f : frequencies_hz_) RequireValidAt(m, f, LayerWhere(construction, i));
    materials.push_back(&m);
  }
  layers_by_freq_.reserve(frequencies_hz_.size() * materials.size());
  for (double f : frequencies_hz_) {
    for (size_t i = 0; i < materials.size(); ++i) {
      layers_by_freq_.push_back({materials[i]->Permittivity(f), thickness_m_[i]});
    }
  }
}

SlabCoefficients ConstructionResponse::At(size_t k, double incidence_rad,
                                          Polarization polarization) const {
  return LayeredSlabCoefficients(layers_by_freq_.data() + k * num_layers(), num_layers(),
                                 frequencies_hz_.at(k), incidence_rad, polarization);
}

void ConstructionResponse::Reflection(double incidence_rad, Polarization polarization,
                                      std::vector<std::complex<double>>* out) const {
  out->resize(num_frequencies());
  for (size_t k = 0; k < num_frequencies(); ++k) {
    (*out)[k] = At(k, incidence_rad, polarization).reflection;
  }
}

void ConstructionResponse::Coefficients(double incidence_rad, Polarization polarization,
                                        std::vector<SlabCoefficients>* out) const {
  out->resize(num_frequencies());
  for (size_t k = 0; k < num_frequencies(); ++k) (*out)[k] = At(k, incidence_rad, polarization);
}

std::vector<double> LinearFrequencyGrid(double start_hz, double stop_hz, size_t count) {
  std::vector<double> grid(count);
  for (size_t i = 0; i < count; ++i) {
    grid[i] = count == 1 ? start_hz
                         : start_hz + (stop_hz - start_hz) * static_cast<double>(i) /
                                          static_cast<double>(count - 1);
  }
  return grid;
}

double RoughnessSpecularFactor(double roughness_rms_m, double frequency_hz, double incidence_rad) {
  return RoughnessSpecularFactorFromCos(roughness_rms_m, frequency_hz, std::cos(incidence_rad));
}

double RoughnessSpecularFactorFromCos(double roughness_rms_m, double frequency_hz,
                                      double cos_incidence) {
  const double k = 2 * kPi * frequency_hz / kSpeedOfLight;
  const double x = k * roughness_rms_m * cos_incidence;
  return std::exp(-2.0 * x * x);
}

}  // namespace millimap
