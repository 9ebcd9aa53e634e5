#pragma once
// A construction: what a wall, door, pane or object is built of. A stack of ITU-R P.2040 material
// layers (ITU-R P.2040-1 Table 3) with thicknesses, a semantic class, and the surface's properties
// for the 905 nm lidar. The library of constructions is configs/constructions.yaml.

#include <map>
#include <string>
#include <vector>

#include "sim/core/field_table.h"
#include "sim/core/semantic_class.h"
#include "sim/scene/model/construction_spread.h"

namespace millimap {

struct MaterialLayer {
  std::string material;      // ITU-R P.2040 material name: concrete, plasterboard, wood, glass,
                             // ceiling_board, chipboard, floorboard, metal, or air
  double thickness_m = 0.0;  // m, > 0
};

// Surface behaviour at 905 nm (lidar).
struct LidarSurface {
  double reflectance = 0.5;    // diffuse (Lambertian) reflectance, in [0, 1]
  double transmittance = 0.0;  // fraction of the beam that passes through, in [0, 1]

  // The rules of LidarSurfaceFields() and reflectance + transmittance <= 1 (an error without
  // a key names the map).
  bool IsValid(std::string* error) const;
};

// The keys of a construction's lidar: map (configs/constructions.yaml), rules and comments.
const FieldTable<LidarSurface>& LidarSurfaceFields();

struct Construction {
  std::string name;                         // e.g. "stud_wall"
  SemanticClass semantic_class = SemanticClass::kWall;
  std::vector<MaterialLayer> layers;        // front (first hit) to back
  LidarSurface lidar;
  double roughness_rms_m = 0.0;             // m, rms surface height, for the radar scattering lobe

  double TotalThickness() const;
  std::string ToString() const;
};

// The keys of a construction in configs/constructions.yaml that are members: class and lidar:
// (both required). layers: (their materials checked against the design band) and
// roughness_rms_mm (mm, the member is in m) are read by the config layer.
const FieldTable<Construction>& ConstructionFields();

// Constructions by name, with the spread each may be drawn from and the band their materials
// were checked over.
class ConstructionLibrary {
 public:
  // Adds or replaces the construction of that name.
  void Add(Construction construction);
  // Sets the spread of the construction `name` (construction_spread.h).
  void SetSpread(const std::string& name, ConstructionSpread spread);
  // Its spread, or nullptr when it has none.
  const ConstructionSpread* FindSpread(const std::string& name) const;
  // The construction named `name`, or nullptr.
  const Construction* Find(const std::string& name) const;
  // The construction named `name`; throws InputError "<where>: unknown construction 'x'
  // (known: a, b, ...)" when absent.
  const Construction& Require(const std::string& name, const std::string& where) const;
  std::vector<std::string> Names() const;
  size_t size() const { return by_name_.size(); }

  // [min, max] GHz over which every layer's material is defined (0, 0: not checked).
  double band_min_ghz = 0, band_max_ghz = 0;

 private:
  std::map<std::string, Construction> by_name_;
  std::map<std::string, ConstructionSpread> spreads_;
};

}  // namespace millimap
