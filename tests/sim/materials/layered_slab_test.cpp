#include "sim/materials/layered_slab.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sim/materials/itu_material.h"

namespace millimap {
namespace {

using Complex = std::complex<double>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kC = 299792458.0;
constexpr double kDeg = kPi / 180;
const Polarization kBoth[] = {Polarization::kTE, Polarization::kTM};

void ExpectNear(Complex a, Complex b, double tolerance, const std::string& what) {
  EXPECT_NEAR(std::abs(a - b), 0.0, tolerance) << what << ": " << a << " vs " << b;
}

Layer Slab(const char* material, double thickness_m, double f_hz = 79e9) {
  return {RelativePermittivity(material, f_hz), thickness_m};
}

// Independent reference: the product of the layers' characteristic matrices (Born & Wolf
// section 1.6.2), [E; H]_front = M_1 ... M_N [E; H]_back, M = [[cos d, j sin d / Y],
// [j Y sin d, cos d]], d = k0 kz d, Y_TE = kz, Y_TM = eta / kz (kz in units of k0). With
// [B; C] = M [1; Y0]: r = (Y0 B - C) / (Y0 B + C), t = 2 Y0 / (Y0 B + C). Fine for layers
// that are not too lossy (cos and sin of complex d grow as e^{|Im d|}).
SlabCoefficients CharacteristicMatrixReference(const std::vector<Layer>& layers, double f_hz,
                                               double theta, Polarization p) {
  const double k0 = 2 * kPi * f_hz / kC;
  const double s2 = std::sin(theta) * std::sin(theta);
  auto admittance = [&](Complex eta, Complex kz) {
    return p == Polarization::kTE ? kz : eta / kz;
  };
  const Complex y0 = admittance(1.0, std::cos(theta));
  Complex m11 = 1, m12 = 0, m21 = 0, m22 = 1;
  for (const Layer& layer : layers) {
    const Complex kz = std::sqrt(layer.permittivity - s2);
    const Complex y = admittance(layer.permittivity, kz);
    const Complex d = k0 * layer.thickness_m * kz;
    const Complex j(0, 1);
    const Complex a11 = std::cos(d), a12 = j * std::sin(d) / y, a21 = j * y * std::sin(d),
                  a22 = std::cos(d);
    const Complex n11 = m11 * a11 + m12 * a21, n12 = m11 * a12 + m12 * a22;
    const Complex n21 = m21 * a11 + m22 * a21, n22 = m21 * a12 + m22 * a22;
    m11 = n11, m12 = n12, m21 = n21, m22 = n22;
  }
  const Complex b = m11 + m12 * y0, c = m21 + m22 * y0;
  return {(y0 * b - c) / (y0 * b + c), 2.0 * y0 / (y0 * b + c)};
}

TEST(LayeredSlabTest, SingleSlabEqualsClosedForm) {
  const std::pair<const char*, double> slabs[] = {
      {"plasterboard", 0.0125}, {"glass", 0.006}, {"wood", 0.04},
      {"concrete", 0.1},        {"chipboard", 0.018}, {"metal", 0.001}};
  for (const auto& [material, d] : slabs) {
    for (double f_ghz : {10.0, 77.0, 79.0, 81.0}) {
      const Layer layer = Slab(material, d, f_ghz * 1e9);
      for (double theta_deg : {0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 89.0}) {
        for (Polarization p : kBoth) {
          const std::string what = std::string(material) + " " + std::to_string(f_ghz) +
                                   " GHz " + std::to_string(theta_deg) + " deg " + ToString(p);
          const SlabCoefficients tmm =
              LayeredSlabCoefficients({layer}, f_ghz * 1e9, theta_deg * kDeg, p);
          const SlabCoefficients closed = SingleSlabClosedForm(
              layer.permittivity, layer.thickness_m, f_ghz * 1e9, theta_deg * kDeg, p);
          ExpectNear(tmm.reflection, closed.reflection, 1e-6, what + " R");
          ExpectNear(tmm.transmission, closed.transmission, 1e-6, what + " T");
        }
      }
    }
  }
}

TEST(LayeredSlabTest, SlabTableOfFactsAt79GHzNormalIncidence) {
  // ITU-R P.2040 eq. (37)-(38), computed by hand: plasterboard 12.5 mm |R| 0.21, -6.8 dB; glass 6
  // mm 0.32, -6.2 dB; wood 40 mm 0.17, -23.8 dB; concrete 100 mm about -102 dB.
  const struct {
    const char* material;
    double thickness_m;
    double abs_r;
    double t_db;
    double t_db_tolerance;
  } cases[] = {{"plasterboard", 0.0125, 0.21, -6.8, 0.05},
               {"glass", 0.006, 0.32, -6.2, 0.05},
               {"wood", 0.04, 0.17, -23.8, 0.05},
               {"concrete", 0.1, -1, -102, 0.5}};
  for (const auto& c : cases) {
    for (Polarization p : kBoth) {
      const SlabCoefficients s =
          LayeredSlabCoefficients({Slab(c.material, c.thickness_m)}, 79e9, 0.0, p);
      if (c.abs_r >= 0) {
        EXPECT_NEAR(std::abs(s.reflection), c.abs_r, 0.005) << c.material;
      }
      EXPECT_NEAR(AmplitudeDb(s.transmission), c.t_db, c.t_db_tolerance) << c.material;
    }
  }
}

TEST(LayeredSlabTest, StackEqualsCharacteristicMatrixProduct) {
  // Plasterboard / air / plasterboard (a stud wall) and glass / air / glass (double glazing).
  const std::vector<std::vector<Layer>> stacks = {
      {Slab("plasterboard", 0.0125), Slab("air", 0.075), Slab("plasterboard", 0.0125)},
      {Slab("glass", 0.006), Slab("air", 0.012), Slab("glass", 0.006)},
      {Slab("wood", 0.004), Slab("air", 0.032), Slab("wood", 0.004)}};
  for (const auto& stack : stacks) {
    for (double theta_deg : {0.0, 35.0, 70.0}) {
      for (Polarization p : kBoth) {
        const SlabCoefficients tmm = LayeredSlabCoefficients(stack, 79e9, theta_deg * kDeg, p);
        const SlabCoefficients ref =
            CharacteristicMatrixReference(stack, 79e9, theta_deg * kDeg, p);
        ExpectNear(tmm.reflection, ref.reflection, 1e-9, "R");
        ExpectNear(tmm.transmission, ref.transmission, 1e-9, "T");
      }
    }
  }
}

TEST(LayeredSlabTest, SplittingALayerChangesNothing) {
  // 40 mm of wood is 13 mm + 27 mm of wood (the recursion composes the parts).
  const SlabCoefficients whole = LayeredSlabCoefficients({Slab("wood", 0.04)}, 79e9, 0.5,
                                                         Polarization::kTM);
  const SlabCoefficients split = LayeredSlabCoefficients(
      {Slab("wood", 0.013), Slab("wood", 0.027)}, 79e9, 0.5, Polarization::kTM);
  ExpectNear(whole.reflection, split.reflection, 1e-12, "R");
  ExpectNear(whole.transmission, split.transmission, 1e-12, "T");
}

TEST(LayeredSlabTest, ZeroThicknessAndAirLayersAreTransparent) {
  for (Polarization p : kBoth) {
    const double theta = 40 * kDeg;
    // A zero-thickness glass layer alone: R = 0, T = 1 (its two interfaces cancel exactly:
    // (r01 + r10) / (1 + r01 r10) = 0).
    const SlabCoefficients zero = LayeredSlabCoefficients({Slab("glass", 0.0)}, 79e9, theta, p);
    ExpectNear(zero.reflection, 0.0, 1e-15, "zero-thickness R");
    ExpectNear(zero.transmission, 1.0, 1e-15, "zero-thickness T");
    // An air layer of thickness d: R = 0, T = exp(-j k0 d cos(theta)) (free-space phase).
    const double d = 0.0371;
    const SlabCoefficients air = LayeredSlabCoefficients({Slab("air", d)}, 79e9, theta, p);
    const double phase = 2 * kPi * 79e9 / kC * d * std::cos(theta);
    ExpectNear(air.reflection, 0.0, 1e-15, "air R");
    ExpectNear(air.transmission, std::polar(1.0, -phase), 1e-12, "air T");
    // Inserting a zero-thickness layer into a stack changes nothing.
    const std::vector<Layer> stack = {Slab("plasterboard", 0.0125), Slab("air", 0.075),
                                      Slab("plasterboard", 0.0125)};
    std::vector<Layer> with_zero = stack;
    with_zero.insert(with_zero.begin() + 1, Slab("metal", 0.0));
    const SlabCoefficients a = LayeredSlabCoefficients(stack, 79e9, theta, p);
    const SlabCoefficients b = LayeredSlabCoefficients(with_zero, 79e9, theta, p);
    ExpectNear(a.reflection, b.reflection, 1e-9, "inserted zero layer R");
    ExpectNear(a.transmission, b.transmission, 1e-9, "inserted zero layer T");
  }
  const SlabCoefficients empty = LayeredSlabCoefficients({}, 79e9, 0.3, Polarization::kTE);
  EXPECT_EQ(empty.reflection, Complex(0, 0));
  EXPECT_EQ(empty.transmission, Complex(1, 0));
}

// Known answer at grazing incidence: the front face reflects totally (r_TE = -1, r_TM = +1,
// T = 0), an air gap behind it included (a stud wall), and the coefficients tend to that limit;
// a stack of air alone, or of a zero-thickness layer, stays transparent.
TEST(LayeredSlabTest, GrazingIncidenceReflectsTotallyAirGapsIncluded) {
  const std::vector<Layer> stud = {Slab("plasterboard", 0.0125), Slab("air", 0.075),
                                   Slab("plasterboard", 0.0125)};
  for (Polarization p : kBoth) {
    const Complex limit = p == Polarization::kTE ? -1.0 : 1.0;
    for (double theta : {kPi / 2, kPi / 2 - 1e-9}) {
      const SlabCoefficients c = LayeredSlabCoefficients(stud, 79e9, theta, p);
      ExpectNear(c.reflection, limit, 1e-12, "stud wall R at grazing");
      ExpectNear(c.transmission, 0.0, 1e-12, "stud wall T at grazing");
    }
    const SlabCoefficients near = LayeredSlabCoefficients(stud, 79e9, 89.99 * kDeg, p);
    EXPECT_TRUE(std::isfinite(std::abs(near.reflection)));
    ExpectNear(near.reflection, limit, 0.01, "stud wall R at 89.99 deg");
    const SlabCoefficients air = LayeredSlabCoefficients({Slab("air", 0.05)}, 79e9, kPi / 2, p);
    ExpectNear(air.reflection, 0.0, 1e-15, "air R at grazing");
    ExpectNear(air.transmission, 1.0, 1e-15, "air T at grazing");
    const SlabCoefficients zero = LayeredSlabCoefficients({Slab("glass", 0.0)}, 79e9, kPi / 2, p);
    ExpectNear(zero.reflection, 0.0, 1e-15, "zero-thickness R at grazing");
    ExpectNear(zero.transmission, 1.0, 1e-15, "zero-thickness T at grazing");
  }
}

TEST(LayeredSlabTest, EnergyIsConserved) {
  // Lossless layers (real eta): |R|^2 + |T|^2 = 1, both ends are air.
  const std::vector<Layer> lossless = {{4.0, 0.0031}, {1.0, 0.01}, {2.25, 0.0057}, {9.0, 0.002}};
  // The real materials: |R|^2 + |T|^2 <= 1 (absorption).
  const std::vector<Layer> lossy = {Slab("plasterboard", 0.0125), Slab("air", 0.075),
                                    Slab("concrete", 0.02), Slab("glass", 0.006)};
  for (double f_ghz : {77.0, 79.3, 81.0}) {
    for (double theta_deg : {0.0, 20.0, 50.0, 80.0}) {
      for (Polarization p : kBoth) {
        const SlabCoefficients a =
            LayeredSlabCoefficients(lossless, f_ghz * 1e9, theta_deg * kDeg, p);
        EXPECT_NEAR(std::norm(a.reflection) + std::norm(a.transmission), 1.0, 1e-12);
        const SlabCoefficients b = LayeredSlabCoefficients(lossy, f_ghz * 1e9, theta_deg * kDeg, p);
        const double total = std::norm(b.reflection) + std::norm(b.transmission);
        EXPECT_LT(total, 1.0);
        EXPECT_GT(total, 0.0);
      }
    }
  }
}

TEST(LayeredSlabTest, TeEqualsTmAtNormalIncidence) {
  const std::vector<Layer> stack = {Slab("wood", 0.004), Slab("air", 0.032), Slab("wood", 0.004)};
  const SlabCoefficients te = LayeredSlabCoefficients(stack, 78e9, 0.0, Polarization::kTE);
  const SlabCoefficients tm = LayeredSlabCoefficients(stack, 78e9, 0.0, Polarization::kTM);
  ExpectNear(te.reflection, tm.reflection, 1e-14, "R");
  ExpectNear(te.transmission, tm.transmission, 1e-14, "T");
  const Complex eta = RelativePermittivity("glass", 79e9);
  ExpectNear(HalfSpaceFresnel(eta, 0.0, Polarization::kTE).reflection,
             HalfSpaceFresnel(eta, 0.0, Polarization::kTM).reflection, 1e-15, "half-space R");
  // ... and (1 - sqrt(eta)) / (1 + sqrt(eta)) there.
  ExpectNear(HalfSpaceFresnel(eta, 0.0, Polarization::kTE).reflection,
             (1.0 - std::sqrt(eta)) / (1.0 + std::sqrt(eta)), 1e-15, "normal-incidence R");
}

TEST(LayeredSlabTest, LosslessAnalyticCases) {
  const double f = 79e9;
  const double lambda = kC / f;
  const double n = 2.0;  // eta = 4
  // Half-wave slab (d = lambda / 2n) at normal incidence: reflections cancel, R = 0.
  const SlabCoefficients half =
      LayeredSlabCoefficients({{n * n, lambda / (2 * n)}}, f, 0.0, Polarization::kTE);
  EXPECT_NEAR(std::abs(half.reflection), 0.0, 1e-12);
  // Quarter-wave slab: characteristic matrix [[0, j/n], [j n, 0]] gives
  // R = (1 - n^2) / (1 + n^2) = -0.6.
  const SlabCoefficients quarter =
      LayeredSlabCoefficients({{n * n, lambda / (4 * n)}}, f, 0.0, Polarization::kTE);
  ExpectNear(quarter.reflection, (1 - n * n) / (1 + n * n), 1e-12, "quarter-wave R");
  // Brewster angle atan(n): no TM reflection from any lossless slab thickness.
  const SlabCoefficients brewster =
      LayeredSlabCoefficients({{n * n, 0.0123}}, f, std::atan(n), Polarization::kTM);
  EXPECT_NEAR(std::abs(brewster.reflection), 0.0, 1e-12);
  const SlabCoefficients brewster_te =
      LayeredSlabCoefficients({{n * n, 0.0123}}, f, std::atan(n), Polarization::kTE);
  EXPECT_GT(std::abs(brewster_te.reflection), 0.1);
}

TEST(LayeredSlabTest, ThickLossySlabTendsToTheHalfSpace) {
  // 1 m of concrete (~1 dB/mm one way, P.2040: about -102 dB per 100 mm): the echo from the back
  // is gone, R = the half-space Gamma.
  for (double theta_deg : {0.0, 45.0}) {
    for (Polarization p : kBoth) {
      const Layer concrete = Slab("concrete", 1.0);
      const SlabCoefficients s = LayeredSlabCoefficients({concrete}, 79e9, theta_deg * kDeg, p);
      ExpectNear(s.reflection,
                 HalfSpaceFresnel(concrete.permittivity, theta_deg * kDeg, p).reflection, 1e-12,
                 "R");
      EXPECT_LT(std::abs(s.transmission), 1e-50);
    }
  }
}

TEST(LayeredSlabTest, HalfSpaceReflectionMatchesP2040WithDocumentedTmSign) {
  // P.2040 section 2.2.1, written out: with c = cos(theta), w = sqrt(eta - sin^2 theta),
  // R_TE = (c - w) / (c + w); R_TM(P.2040) = (eta c - w) / (eta c + w) = -R_TM(here).
  const Complex eta = RelativePermittivity("concrete", 79e9);
  for (double theta_deg : {0.0, 10.0, 45.0, 80.0}) {
    const double c = std::cos(theta_deg * kDeg);
    const Complex w = std::sqrt(eta - std::pow(std::sin(theta_deg * kDeg), 2));
    ExpectNear(HalfSpaceFresnel(eta, theta_deg * kDeg, Polarization::kTE).reflection,
               (c - w) / (c + w), 1e-14, "TE");
    ExpectNear(HalfSpaceFresnel(eta, theta_deg * kDeg, Polarization::kTM).reflection,
               -(eta * c - w) / (eta * c + w), 1e-14, "TM");
  }
}

TEST(LayeredSlabTest, HalfSpaceTransmissionAmplitudes) {
  const Complex eta = 6.25;  // n = 2.5
  const double theta = 30 * kDeg;
  // TE: t = 1 + r (E tangential, continuous).
  const SlabCoefficients te = HalfSpaceFresnel(eta, theta, Polarization::kTE);
  ExpectNear(te.transmission, 1.0 + te.reflection, 1e-15, "TE t");
  // TM: power balance for a lossless medium, |r|^2 + (n cos(theta_t) / cos(theta)) |t|^2 = 1.
  const SlabCoefficients tm = HalfSpaceFresnel(eta, theta, Polarization::kTM);
  const double cos_t = std::sqrt(1 - std::pow(std::sin(theta) / 2.5, 2));
  EXPECT_NEAR(std::norm(tm.reflection) + 2.5 * cos_t / std::cos(theta) * std::norm(tm.transmission),
              1.0, 1e-12);
}

TEST(LayeredSlabTest, MetalSheetReflectsEverythingWithoutOverflow) {
  for (double theta_deg : {0.0, 60.0, 90.0}) {
    for (Polarization p : kBoth) {
      const SlabCoefficients s =
          LayeredSlabCoefficients({Slab("metal", 0.0015)}, 79e9, theta_deg * kDeg, p);
      EXPECT_TRUE(std::isfinite(s.reflection.real()) && std::isfinite(s.reflection.imag()));
      EXPECT_GT(std::abs(s.reflection), 0.99);
      EXPECT_EQ(std::abs(s.transmission), 0.0);
    }
  }
  // Normal incidence: R = Gamma of the half-space metal, 0.999 (P.2040 Table 3).
  EXPECT_NEAR(std::abs(LayeredSlabCoefficients({Slab("metal", 0.0015)}, 79e9, 0.0,
                                               Polarization::kTE)
                           .reflection),
              0.999, 0.0005);
}

TEST(LayeredSlabTest, RejectsAnglesOutsideTheQuarterCircle) {
  EXPECT_THROW(LayeredSlabCoefficients({Slab("wood", 0.01)}, 79e9, -0.1, Polarization::kTE),
               std::invalid_argument);
  EXPECT_THROW(HalfSpaceFresnel(2.0, 1.6, Polarization::kTM), std::invalid_argument);
}

}  // namespace
}  // namespace millimap
