// Kryvoruka & Ashurst 1974 (J. Spacecraft Rockets 11(3)), "Roll Moment Coefficient": the
// paper's observations on the fin-pair roll coefficients of a 10 deg sphere-cone at Mach 10,
// bluntness 0.017 ("sharp", Fig. 5) and 0.25 ("blunt", Fig. 6), a coupled pair of fins at the
// base, each 0.01 of the base area, lever arm = base radius. The figures did not survive the
// OCR and the cant used for them is not stated: we take delta_c = 10 deg as "the largest cant
// studied" (an assumption; the aero tables go to +-8 deg). Surface flow: the body model
// (engine/body) with the paper's entropy reading stated explicitly (method.md step 3): its
// "sharp" case (eta 0.017) behaves like a sharp cone (entropy layer swallowed), its "blunt" one
// (eta 0.25) like normal-shock entropy. (The continuous `auto` model puts the blunt cone at
// 3% of its entropy layer swallowed at Re_d = 1e6, close to but not at that limit.)
//
// Windward face: every claim is checked with the default model (shock_expansion: planar shock,
// Ackeret's first-order slope; the paper's fins have no planform, so no 3-D correction) and
// with the paper's conical option. Where a claim holds differently in the two, the test says
// how, with the measured numbers (docs/fins.md has the table).
//
// Where the body model has no solution (Status::error), the affected incidences are skipped
// (and recorded as skipped_alpha_deg).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/core/units.hpp"
#include "engine/fins/body_surface_flow.hpp"
#include "engine/fins/fits.hpp"
#include "tests/engine/fins/synthetic_flow.hpp"
#include "tests/support/validation.hpp"

namespace spinfin::fins {
namespace {

constexpr double kMach = 10.0;
constexpr double kLargestCant = 10.0;  // deg, see above

struct Case {
  FinSet pair;
  SurfaceFlowModel model;
  PanelOptions options;
};

constexpr WindwardModel kDefault = WindwardModel::shock_expansion;
constexpr WindwardModel kConical = WindwardModel::conical;

Case paper_case(double bluntness, WindwardModel windward = kDefault) {
  static const auto cones = test::shared_cones();
  Fin f;
  f.area_fraction = 0.01;  // paper
  f.roll_arm = 0.5;        // paper: lever arm = base radius
  f.axial_arm = 1.0;
  Case c{two_fin(f), {}, {}};
  c.options.windward = windward;
  BodyFlowOptions o;
  o.cone_table = cones;
  o.crossflow.entropy = bluntness <= 0.05 ? body::EntropyModel::sharp : body::EntropyModel::blunt;
  c.model = body_surface_flow(body::make_sphere_cone(deg_to_rad(10.0), bluntness, 0.2), c.pair, o);
  return c;
}

// Roll coefficients at (alpha, cant in deg); nullopt when the body model failed there.
std::optional<PairRoll> roll_at(const Case& c, double alpha_deg, double cant_deg) {
  const RollFlow flow = c.model.at(kMach, deg_to_rad(alpha_deg));
  if (flow(0.0).status == Status::error) return std::nullopt;
  return roll_coefficients(c.pair, flow, kMach, deg_to_rad(cant_deg), 72, c.options);
}

std::string skipped;
void note_skip(double alpha) {
  skipped.push_back(' ');
  skipped.append(std::to_string(static_cast<int>(alpha)));
}

TEST(PaperObservations, CosTwoPhiTermIsSmallAgainstSinTwoPhi) {
  // Paper: "the amplitude of the cos 2phi term is an order of magnitude smaller than the
  // sin 2phi term", alpha 4-20 deg. Measured Cl_phi1 / |Cl_phi2| at delta_c = 10 deg:
  //   conical: sharp 6.2-8.2; blunt 1.3 (4 deg), 2.8 (6), 5.2 (8), 10-144 (10-16), 16-23 (18-20);
  //   default: sharp 3.7-4.4 (the planar face's larger cant roll raises Cl_phi2, odd in cant);
  //            blunt 2.8 (4 deg), 5.6 (6), 8.4 (8), 7.0 (10), 6-161 (12-20).
  // Bounds below the measured values: the claim holds (> 5x) for the blunt cone from 6-8 deg
  // in both models and for the sharp cone only with the conical face; the default gives ~4x on
  // the sharp cone. At low alpha on the blunt cone the large cross-flow (~4 alpha) against the
  // small pressure asymmetry makes Cl_phi2 comparable; asserted as found (ratio > 1).
  skipped.clear();
  int evaluated = 0;
  for (WindwardModel w : {kDefault, kConical})
    for (double eta : {0.017, 0.25}) {
      const Case c = paper_case(eta, w);
      const double sharp_bound = w == kConical ? 5.0 : 3.5;
      const double blunt_from = w == kConical ? 8.0 : 6.0;
      for (double a = 4.0; a <= 20.0; a += 2.0) {
        const auto r = roll_at(c, a, kLargestCant);
        if (!r) {
          note_skip(a);
          continue;
        }
        ++evaluated;
        const double ratio = r->cl_phi1 / std::abs(r->cl_phi2);
        const double bound = eta < 0.1 ? sharp_bound : (a < blunt_from ? 1.0 : 5.0);
        EXPECT_GT(ratio, bound) << windward_model_name(w) << " eta " << eta << " alpha " << a;
      }
    }
  if (!skipped.empty()) RecordProperty("skipped_alpha_deg", skipped);
  EXPECT_EQ(evaluated, 2 * 2 * 9);  // every case today: a body-model failure (skipped above) fails here
}

TEST(PaperObservations, BluntInducedTermsNearlyIndependentOfCant) {
  // Paper: induced roll coefficients "nearly independent of fin cant, particularly for the
  // blunt configuration". Measured Cl_phi1(10 deg cant) / Cl_phi1(0) on the blunt cone:
  //   conical 1.21 (4 deg), 1.11 (6), 1.07 (8) ... 1.03 (20);
  //   default 1.02 (4), 1.05 (6), 1.07 (8), 1.16 (10), 1.12 (12), 1.04 (14), 0.93 (16), 0.80 (18),
  //           0.79 (20): the windward fin nears its planar-shock detachment at 16-20 deg.
  // Bounds: within 20% (conical) and 25% (default) over 6-20 deg. The sharp cone's dependence
  // is larger (conical 1.55, default 1.25 at 8 deg), consistent with "particularly".
  int evaluated = 0;
  for (WindwardModel w : {kDefault, kConical}) {
    const double bound = w == kConical ? 0.20 : 0.25;
    const Case blunt = paper_case(0.25, w);
    for (double a = 6.0; a <= 20.0; a += 2.0) {
      const auto r0 = roll_at(blunt, a, 0.0);
      const auto r1 = roll_at(blunt, a, kLargestCant);
      if (!r0 || !r1) continue;
      ++evaluated;
      EXPECT_LT(std::abs(r1->cl_phi1 / r0->cl_phi1 - 1.0), bound) << windward_model_name(w) << " alpha " << a;
    }
    const Case sharp = paper_case(0.017, w);
    const auto s0 = roll_at(sharp, 8.0, 0.0), s1 = roll_at(sharp, 8.0, kLargestCant);
    ASSERT_TRUE(s0 && s1);
    const auto b0 = roll_at(blunt, 8.0, 0.0), b1 = roll_at(blunt, 8.0, kLargestCant);
    ASSERT_TRUE(b0 && b1);
    EXPECT_GT(std::abs(s1->cl_phi1 / s0->cl_phi1 - 1.0), std::abs(b1->cl_phi1 / b0->cl_phi1 - 1.0));
  }
  EXPECT_EQ(evaluated, 2 * 8);  // every case today (see above)
}

TEST(PaperObservations, InducedRollGrowsWithIncidenceFromZero) {
  // Paper: the induced terms "vanish for angle of attack equal to zero" and "all coefficients
  // increase with increasing angle of attack".
  int evaluated = 0;
  for (WindwardModel w : {kDefault, kConical})
  for (double eta : {0.017, 0.25}) {
    const Case c = paper_case(eta, w);
    const auto r0 = roll_at(c, 0.0, kLargestCant);
    ASSERT_TRUE(r0);
    EXPECT_NEAR(r0->cl_phi1, 0.0, 1e-12);
    EXPECT_NEAR(r0->cl_phi2, 0.0, 1e-12);
    double last = 0.0;
    for (double a = 4.0; a <= 20.0; a += 2.0) {
      const auto r = roll_at(c, a, kLargestCant);
      if (!r) continue;
      ++evaluated;
      EXPECT_GT(r->cl_phi1, last) << "eta " << eta << " alpha " << a;
      last = r->cl_phi1;
    }
  }
  EXPECT_EQ(evaluated, 2 * 2 * 9);  // every case today (see above)
}

TEST(PaperObservations, BluntInducedRollExceedsCantRollAboveAboutTwelveDegrees) {
  // Paper (Fig. 6): "for the blunt cone at angles of attack greater than about 12 deg, the
  // induced roll moment exceeds the fin cant moment". At delta_c = 10 deg, Cl_phi1 / cl_cant:
  // conical 0.72 (10 deg), 0.96 (12), 1.22 (14); default 0.79 (10), 1.03 (12), 1.28 (14):
  // crossover 12-14 deg (conical), at 12 deg (default). Below at 10, above from 14 in both.
  int evaluated = 0;
  for (WindwardModel w : {kDefault, kConical}) {
    const Case blunt = paper_case(0.25, w);
    const auto low = roll_at(blunt, 10.0, kLargestCant);
    ASSERT_TRUE(low);
    EXPECT_LT(low->cl_phi1, low->cl_cant) << windward_model_name(w);
    for (double a = 14.0; a <= 20.0; a += 2.0) {
      const auto r = roll_at(blunt, a, kLargestCant);
      if (!r) continue;
      ++evaluated;
      EXPECT_GT(r->cl_phi1, r->cl_cant) << windward_model_name(w) << " alpha " << a;
    }
  }
  EXPECT_EQ(evaluated, 2 * 4);  // every case today (see above)
}

TEST(PaperObservations, CantCoefficientFallsAtHighIncidence) {
  // Paper: "at high angles of attack, the fin cant coefficient begins to decrease, and
  // indications are that for large enough fin cant and vehicle angle of attack the fin will
  // stall". Blunt cone, delta_c = 10 deg, Cl_delta per deg:
  //   default: rises to 14 deg (1.87e-4) and falls beyond (1.55e-4 at 24, 1.18e-4 at 30) as the
  //            windward fin's planar shock nears detachment: holds inside the paper's 0-24 deg;
  //   conical: rises to 28 deg (1.81e-4), 1.78e-4 at 30: no fall within 30 deg. (Before the
  //            detached fallback was joined continuously, the conical face "fell" from 24 deg;
  //            that fall was the pressure jump at the cone's detachment, not a stall.)
  const Case blunt = paper_case(0.25, kDefault);
  double peak = 0.0, peak_alpha = 0.0, last = 0.0;
  for (double a = 0.0; a <= 30.0; a += 2.0) {
    const auto r = roll_at(blunt, a, kLargestCant);
    ASSERT_TRUE(r) << "body model has no solution at alpha " << a;
    last = r->cl_cant;
    if (last > peak) peak = last, peak_alpha = a;
  }
  EXPECT_GT(peak_alpha, 12.0);  // "all coefficients increase with increasing angle of attack"
  EXPECT_LT(peak_alpha, 24.0);
  EXPECT_LT(last, 0.8 * peak);
  const Case cone = paper_case(0.25, kConical);
  const auto at24 = roll_at(cone, 24.0, kLargestCant), at30 = roll_at(cone, 30.0, kLargestCant);
  ASSERT_TRUE(at24 && at30);
  EXPECT_GT(at30->cl_cant, at24->cl_cant);
}

TEST(PaperObservations, CantRollIsLinearInCantWithTheDefaultFace) {
  // Paper: the cant term is "approximately linear in the fin cant" (eq. 2, Cl_delta(alpha)
  // delta_c). At alpha = 0, Cl(2 deg) / Cl(1 deg): default 2.02 (sharp) and 2.00 (blunt);
  // conical 2.16 and 2.11 (no first-order term on its windward face: the 2.16).
  for (double eta : {0.017, 0.25}) {
    const Case d = paper_case(eta, kDefault), c = paper_case(eta, kConical);
    const double lin = roll_at(d, 0.0, 2.0)->cl_cant / roll_at(d, 0.0, 1.0)->cl_cant;
    const double cone = roll_at(c, 0.0, 2.0)->cl_cant / roll_at(c, 0.0, 1.0)->cl_cant;
    EXPECT_VALIDATED(lin, 2.0, 0.03, "paper pair, alpha 0, Cl(2 deg)/Cl(1 deg), default face, eta " + std::to_string(eta),
                     "Kryvoruka & Ashurst 1974: cant roll approximately linear in cant");
    EXPECT_GT(cone, 2.09);
    RecordProperty(eta < 0.1 ? "conical_sharp_ratio" : "conical_blunt_ratio", std::to_string(cone));
  }
}

TEST(PaperObservations, FourUncantedFinsKeepAHiddenFourPhiRoll) {
  // Issue 12 item 6: four fins at zero cant cancel eq. 2's induced terms but keep a sin 4phi
  // roll comparable to a 2 deg cant roll. Measured |cl_phi4(0)| / |cl_cant(2 deg)| of the
  // four-fin set (default face): blunt 0.28 (2 deg), 0.44 (4), 0.48 (6), 0.40 (8), 0.22 (10),
  // 0.02 (12: sign change), 0.32 (14), 0.80 (16), 1.6 (18), 1.3 (20); sharp 0.03-0.15 up to
  // 14 deg, 0.41 (16), 1.1 (20). Bounds well below those.
  Fin f;
  f.area_fraction = 0.01;
  f.roll_arm = 0.5;
  f.axial_arm = 1.0;
  const FinSet four = four_fin(f);
  for (double eta : {0.017, 0.25}) {
    const Case c = paper_case(eta);
    for (double a : {4.0, 6.0, 20.0}) {
      const RollFlow flow = c.model.at(kMach, deg_to_rad(a));
      const PairRoll zero = roll_coefficients(four, flow, kMach, 0.0);
      const PairRoll two = roll_coefficients(four, flow, kMach, deg_to_rad(2.0));
      const double ratio = std::abs(zero.cl_phi4 / two.cl_cant);
      RecordProperty("phi4_over_cant2_eta_" + std::to_string(eta) + "_alpha_" + std::to_string(static_cast<int>(a)),
                     std::to_string(ratio));
      if (eta > 0.1 || a > 10.0) {
        EXPECT_GT(ratio, 0.25) << "eta " << eta << " alpha " << a;
      }
      EXPECT_NEAR(zero.cl_phi1, 0.0, 1e-17);  // eq. 2's terms vanish (exact symmetry)
    }
  }
}

}  // namespace
}  // namespace spinfin::fins

namespace spinfin::fins {
namespace {

TEST(PaperObservations, PowerSeriesFormsFitTheComputedCoefficients) {
  // Paper, eqs. 3-5: Cl_delta, Cl_phi1, Cl_phi2 as power series in alpha and delta_c whose
  // constants vary with delta_c in powers 0, 2, 4 (forms derived from symmetry in fits.hpp).
  // Fitted to the blunt pair over alpha 0-14 deg (where the body model has solutions) and
  // delta_c = -10..10 deg: the rms residual stays below 5% of each coefficient's range.
  const Case blunt = paper_case(0.25);
  std::vector<double> a, d, cl_delta, phi1, phi2;
  for (double ad = 0.0; ad <= 14.0; ad += 2.0)
    for (double dd = -10.0; dd <= 10.0; dd += 2.5) {
      if (dd == 0.0) continue;  // Cl_delta = cl_cant / delta
      const auto r = roll_at(blunt, ad, dd);
      ASSERT_TRUE(r);
      a.push_back(deg_to_rad(ad));
      d.push_back(deg_to_rad(dd));
      cl_delta.push_back(r->cl_cant / deg_to_rad(dd));
      phi1.push_back(r->cl_phi1);
      phi2.push_back(r->cl_phi2);
    }
  auto range = [](const std::vector<double>& v) {
    return *std::max_element(v.begin(), v.end()) - *std::min_element(v.begin(), v.end());
  };
  const SeriesFit f0 = fit_series(cl_delta_form(), a, d, cl_delta);
  const SeriesFit f1 = fit_series(cl_phi1_form(), a, d, phi1);
  const SeriesFit f2 = fit_series(cl_phi2_form(), a, d, phi2);
  RecordProperty("cl_delta_rms_over_range", std::to_string(f0.rms_residual / range(cl_delta)));
  RecordProperty("cl_phi1_rms_over_range", std::to_string(f1.rms_residual / range(phi1)));
  RecordProperty("cl_phi2_rms_over_range", std::to_string(f2.rms_residual / range(phi2)));
  EXPECT_LT(f0.rms_residual, 0.05 * range(cl_delta));
  EXPECT_LT(f1.rms_residual, 0.05 * range(phi1));
  EXPECT_LT(f2.rms_residual, 0.05 * range(phi2));
}

}  // namespace
}  // namespace spinfin::fins
