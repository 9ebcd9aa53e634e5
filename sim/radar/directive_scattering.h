#pragma once
// Rough-surface reflection for the radar path tracer.
//
// A surface of rms height h keeps only part of its reflection coherent (the specular, mirror
// image path); the rest is scattered diffusely into a lobe around the specular direction.
// - Coherent fraction of the field, Rayleigh roughness (Ament / Beckmann & Spizzichino 1963):
//     rho = exp(-8 (pi h cos(theta_i) / lambda)^2),  so the coherent power is |R|^2 rho^2 and
//     the diffuse power |R|^2 (1 - rho^2).
// - Directive diffuse lobe (Degli-Esposti et al., IEEE Trans. Antennas Propag. 55(1), 2007):
//     f(psi) = ((1 + cos psi) / 2)^alpha, psi = angle between the scattered and the specular
//     directions; normalised over the sphere, int f dOmega = 4 pi / (alpha + 1), so the
//     scattered intensity per unit diffuse power is p(psi) = (alpha + 1) / (4 pi) f(psi) [1/sr].
//     (The part of the lobe below the surface at grazing incidence is not renormalised.)

namespace millimap {

// rho(h, theta_i, lambda) above; cos_incidence = |cos theta_i|.
double RayleighRoughnessFactor(double roughness_rms_m, double cos_incidence, double wavelength_m);

// p(psi) above, from cos psi; alpha >= 0.
double DirectiveLobeDensity(double cos_psi, double alpha);

}  // namespace millimap
