#pragma once
// What soot does to a sensor of wavelength lambda, from the visible extinction a smoke field
// carries (smoke_field.h: alpha at 550 nm, where visibility is defined).
//
// Extinction: alpha = K_e f_v / lambda, with f_v the soot volume fraction and K_e the
// dimensionless extinction coefficient (alpha = K_m rho_soot, K_m = K_e / (rho_p lambda)).
// K_e of post-flame soot is nearly constant from the visible into the near infrared (Widmann,
// Yang, Smith, Manzello & Mulholland, "Measurement of the optical extinction coefficients of
// post-flame soot in the infrared", Combustion and Flame 134, 2003), so
//   alpha(lambda) = alpha(550 nm) * 550 nm / lambda    (0.608 at 905 nm).
//
// Backscatter: beta = alpha(lambda) / S(lambda), S the smoke's lidar ratio (extinction to
// backscatter, sr). Raman and polarisation lidars measured it for smoke at 355, 532 and 1064 nm
// (Haarig, Ansmann, Baars et al., "Depolarization and lidar ratios at 355, 532, and 1064 nm and
// microphysical properties of aged tropospheric and stratospheric Canadian wildfire smoke",
// Atmos. Chem. Phys. 18, 11847, 2018): 40-45 sr, 65-80 sr and 80-95 sr. Between those we take
// S as a power law in lambda through the mid-values (42.5, 72.5, 87.5 sr); at 905 nm S = 84 sr,
// so beta = 0.0119 alpha(905 nm) / sr. Outside 355-1064 nm S stays at the nearest measured value.
// That smoke is aged and partly coated; fresh flaming-combustion soot absorbs more, which raises
// S. (Fog, as Hahner et al., ICCV 2021 model it, has beta = 0.046 / V = alpha / 65 sr.)

namespace millimap {

// Wavelength at which visibility, and so a smoke field's alpha, is defined, nm.
inline constexpr double kVisibilityWavelengthNm = 550.0;

struct SootOptics {
  double extinction_per_visible = 1;  // alpha(lambda) / alpha(550 nm)
  double lidar_ratio_sr = 84;         // S(lambda) = alpha(lambda) / beta(lambda), sr
  // beta / alpha(550 nm): the backscatter per unit of the smoke field's extinction, 1/sr.
  double BackscatterPerVisibleExtinction() const { return extinction_per_visible / lidar_ratio_sr; }
};

// Soot's optics at `wavelength_nm` (> 0).
SootOptics SootOpticsAt(double wavelength_nm);

}  // namespace millimap
