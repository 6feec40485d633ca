// Aerodynamic table: nodes equal direct evaluation, interpolation error bounded against
// direct evaluation between nodes, periodic roll, file reuse keyed by the hash.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <cstdio>
#include <filesystem>

#include "engine/core/units.hpp"
#include "engine/fins/aero_table.hpp"
#include "tests/engine/fins/synthetic_flow.hpp"

namespace spinfin::fins {
namespace {

TableInputs synthetic_inputs() {
  Fin f;
  f.area_fraction = 0.01;
  f.roll_arm = 0.5;
  f.axial_arm = 1.8;
  TableInputs in;
  in.vehicle_identity = "synthetic four-fin";
  in.fins = four_fin(f);
  in.flow = {"structured_flow k=2", [](double mach, double alpha) { return test::structured_flow(0.6 * mach, alpha, 2.0); }};
  return in;
}

TableGrid small_grid() {
  TableGrid g;
  g.mach = {6.0, 8.0, 10.0};
  for (double a = 0.0; a <= 20.0; a += 2.0) g.alpha.push_back(deg_to_rad(a));
  for (double c = -8.0; c <= 8.0; c += 2.0) g.cant.push_back(deg_to_rad(c));
  g.roll_count = 72;  // 5 deg
  return g;
}

TEST(AeroTable, NodesAndLookupAtNodesEqualDirectEvaluation) {
  const TableInputs in = synthetic_inputs();
  const TableGrid g = small_grid();
  const AeroTable t = AeroTable::build(in, g, 2);
  for (int im : {0, 2})
    for (int ia : {1, 7})
      for (int ic : {0, 6})
        for (int ir : {0, 13, 71}) {
          const double phi = 2.0 * kPi * ir / 72;
          const FinSetLoads d = fin_set_loads(in.fins, in.flow.at(g.mach[im], g.alpha[ia]), g.mach[im], phi, g.cant[ic]);
          const FinSetLoads l = t.lookup(g.mach[im], g.alpha[ia], phi, g.cant[ic]);
          EXPECT_NEAR(l.roll_moment, d.roll_moment, 1e-16);
          EXPECT_NEAR(l.pitch_moment, d.pitch_moment, 1e-15);
          EXPECT_EQ(t.node(im, ia, ic, ir).roll_moment, d.roll_moment);
        }
}

struct TableError {
  double cl = 0.0, cm = 0.0, clp = 0.0, cn = 0.0;  // max error / range of the coefficient
};

// Largest |error| and |value| of C_l, C_m, C_lp, C_n over the points added.
struct ErrorTracker {
  std::array<double, 4> range{}, err{};
  void add(const FinSetLoads& exact, const FinSetLoads& table) {
    const std::array<double, 4> e = {exact.roll_moment, exact.pitch_moment, exact.roll_damping, exact.yaw_moment};
    const std::array<double, 4> t = {table.roll_moment, table.pitch_moment, table.roll_damping, table.yaw_moment};
    for (std::size_t k = 0; k < 4; ++k) {
      range[k] = std::max(range[k], std::abs(e[k]));
      err[k] = std::max(err[k], std::abs(t[k] - e[k]));
    }
  }
  TableError relative() const { return {err[0] / range[0], err[1] / range[1], err[2] / range[2], err[3] / range[3]}; }
};

// Multilinear interpolation error at cell centres (the worst place) against direct evaluation.
TableError interpolation_error(const TableInputs& in, const AeroTable& t, double alpha_max_deg) {
  ErrorTracker e;
  for (double mach : {7.0, 9.0})
    for (double a = 1.0; a < alpha_max_deg; a += 4.0)
      for (double c = -7.0; c < 8.0; c += 4.0)
        for (double r = 2.5; r < 360.0; r += 25.0) {
          const double alpha = deg_to_rad(a), cant = deg_to_rad(c), phi = deg_to_rad(r);
          e.add(fin_set_loads(in.fins, in.flow.at(mach, alpha), mach, phi, cant, in.options), t.lookup(mach, alpha, phi, cant));
        }
  return e.relative();
}

TEST(AeroTable, InterpolationErrorIsBoundedAgainstDirectEvaluation) {
  // With 2 deg alpha and cant and 5 deg roll spacing (second-order error ~ h^2/8 |f''|):
  //  * default (planar shock) model where every fin is attached (alpha <= 12 deg here: fin
  //    incidence up to 8 + 2 x 12 deg): 2.1% of the range for C_l, 2.2% for C_lp; bound 3%;
  //  * conical model over alpha 1-20 deg: 1.3%; bound 1.5% (as before);
  //  * default model over alpha 1-20 deg, where fins reach the planar shock's detachment (the
  //    windward pressure rises steeply over the last degrees before it, fin_panel.cpp): 11%
  //    (C_l) and 29% (C_lp) at the worst cell, recorded, not bounded.
  const TableInputs in = synthetic_inputs();
  const AeroTable t = AeroTable::build(in, small_grid(), 2);
  const TableError attached = interpolation_error(in, t, 12.0);
  RecordProperty("attached_max_error_cl_over_range", std::to_string(attached.cl));
  RecordProperty("attached_max_error_clp_over_range", std::to_string(attached.clp));
  EXPECT_LT(attached.cl, 0.03);
  EXPECT_LT(attached.cm, 0.03);
  EXPECT_LT(attached.clp, 0.03);
  const TableError full = interpolation_error(in, t, 20.0);
  RecordProperty("full_max_error_cl_over_range", std::to_string(full.cl));
  RecordProperty("full_max_error_clp_over_range", std::to_string(full.clp));
  TableInputs conical = synthetic_inputs();
  conical.options.windward = WindwardModel::conical;
  const TableError c = interpolation_error(conical, AeroTable::build(conical, small_grid(), 2), 20.0);
  RecordProperty("conical_max_error_cl_over_range", std::to_string(c.cl));
  EXPECT_LT(c.cl, 0.015);
  EXPECT_LT(c.cm, 0.015);
}

TEST(AeroTable, RollIsPeriodicAndLookupContinuous) {
  const AeroTable t = AeroTable::build(synthetic_inputs(), small_grid(), 1);
  const double m = 8.3, a = deg_to_rad(11.0), c = deg_to_rad(3.3);
  for (double r : {0.0, 0.4, 3.0, 6.2}) {
    EXPECT_NEAR(t.lookup(m, a, r, c).roll_moment, t.lookup(m, a, r + 2.0 * kPi, c).roll_moment, 1e-15);
    EXPECT_NEAR(t.lookup(m, a, r, c).roll_moment, t.lookup(m, a, r - 4.0 * kPi, c).roll_moment, 1e-15);
  }
  // Continuity across a roll grid line (5 deg) and across the 0/360 seam.
  const double eps = 1e-9;
  for (double r : {deg_to_rad(5.0), 0.0})
    EXPECT_NEAR(t.lookup(m, a, r - eps, c).roll_moment, t.lookup(m, a, r + eps, c).roll_moment, 1e-9);
  // ...and across alpha, cant and Mach grid lines (multilinear is C0 everywhere: an ODE
  // integrator sees kinks, never jumps). Coefficients are O(1e-3); 1e-9 is a jump detector.
  const double r = 0.7, ag = deg_to_rad(10.0), cg = deg_to_rad(4.0);
  EXPECT_NEAR(t.lookup(m, ag - eps, r, c).pitch_moment, t.lookup(m, ag + eps, r, c).pitch_moment, 1e-9);
  EXPECT_NEAR(t.lookup(m, a, r, cg - eps).roll_moment, t.lookup(m, a, r, cg + eps).roll_moment, 1e-9);
  EXPECT_NEAR(t.lookup(8.0 - eps, a, r, c).yaw_moment, t.lookup(8.0 + eps, a, r, c).yaw_moment, 1e-9);
}

// roll_slice (the roll balance's sweep over 36 rolls at one Mach, alpha and cant) against
// lookup() itself: the same numbers up to rounding at rolls on nodes, between them, across
// the 0/360 seam and beyond one turn, inside the grid and clamped outside it; a slice taken
// at the wrong cell or weighted a node off differs by the table's variation (percent).
TEST(AeroTable, RollSliceIsTheLookupAtEveryRoll) {
  const AeroTable t = AeroTable::build(synthetic_inputs(), small_grid(), 2);
  double largest_change = 0.0;
  for (const double m : {5.0, 6.0, 7.1, 10.0, 12.0})
    for (const double a : {0.0, deg_to_rad(3.3), deg_to_rad(20.0), deg_to_rad(25.0)})
      for (const double c : {deg_to_rad(-9.0), deg_to_rad(0.7), deg_to_rad(8.0)}) {
        const AeroTableRollSlice slice = t.roll_slice(m, a, c);
        for (const double r : {0.0, deg_to_rad(5.0), 0.123, 1.0, 3.0, 6.27, -0.4, 7.5, 2.0 * kPi}) {
          const FinSetLoads ref = t.lookup(m, a, r, c), got = slice.at(r);
          const double scale = std::abs(ref.normal_force) + std::abs(ref.roll_moment) + std::abs(ref.pitch_moment) + 1e-12;
          EXPECT_NEAR(got.roll_moment, ref.roll_moment, 1e-13 * scale) << m << " " << a << " " << c << " " << r;
          EXPECT_NEAR(got.axial_force, ref.axial_force, 1e-13 * std::abs(ref.axial_force));
          EXPECT_NEAR(got.normal_force, ref.normal_force, 1e-13 * scale);
          EXPECT_NEAR(got.side_force, ref.side_force, 1e-13 * scale);
          EXPECT_NEAR(got.pitch_moment, ref.pitch_moment, 1e-13 * scale);
          EXPECT_NEAR(got.yaw_moment, ref.yaw_moment, 1e-13 * scale);
          EXPECT_NEAR(got.peak_fin_normal_force, ref.peak_fin_normal_force, 1e-13 * scale);
          EXPECT_NEAR(got.roll_damping, ref.roll_damping, 1e-13 * std::abs(ref.roll_damping));
          EXPECT_NEAR(got.pitch_damping, ref.pitch_damping, 1e-13 * std::abs(ref.pitch_damping) + 1e-18);
          EXPECT_NEAR(got.magnus_side_force, ref.magnus_side_force, 1e-13 * scale);
          EXPECT_NEAR(got.magnus_yaw_moment, ref.magnus_yaw_moment, 1e-13 * scale);
          EXPECT_NEAR(got.roll_rate_normal_force, ref.roll_rate_normal_force, 1e-13 * scale);
          EXPECT_NEAR(got.roll_rate_pitch_moment, ref.roll_rate_pitch_moment, 1e-13 * scale);
          EXPECT_EQ(got.status, ref.status);
          largest_change = std::max(largest_change, std::abs(ref.roll_moment - t.lookup(m, a, r + 0.05, c).roll_moment) / scale);
        }
      }
  EXPECT_GT(largest_change, 1e-3);  // the roll moment does vary with roll: the check has teeth
}

TEST(AeroTable, SmoothRollLookupIsC1AndAtLeastAsAccurate) {
  // Catmull-Rom in roll: equals the nodes, continuous slope across roll grid lines (one-sided
  // difference quotients agree to O(h)), and its error at cell centres against direct
  // evaluation is no larger than the multilinear one.
  const TableInputs in = synthetic_inputs();
  const TableGrid g = small_grid();
  const AeroTable t = AeroTable::build(in, g, 2);
  const double m = 8.0, a = g.alpha[5], c = g.cant[3];
  const double node = 2.0 * kPi * 7 / 72;
  EXPECT_NEAR(t.lookup_smooth_roll(m, a, node, c).roll_moment, t.node(1, 5, 3, 7).roll_moment, 1e-15);
  const double h = 1e-6;
  auto f = [&](double r) { return t.lookup_smooth_roll(m, a, r, c).roll_moment; };
  const double left = (f(node) - f(node - h)) / h, right = (f(node + h) - f(node)) / h;
  RecordProperty("slope_left_right", std::to_string(left) + " " + std::to_string(right));
  EXPECT_NEAR(left, right, 1e-3 * std::abs(left) + 1e-9);
  // The linear lookup has a slope jump there (it is only C0).
  auto fl = [&](double r) { return t.lookup(m, a, r, c).roll_moment; };
  const double jump = std::abs((fl(node + h) - fl(node)) / h - (fl(node) - fl(node - h)) / h);
  RecordProperty("linear_slope_jump", std::to_string(jump));
  EXPECT_GT(jump, 10.0 * std::abs(left - right));
  double err_lin = 0.0, err_cub = 0.0;
  for (double rd = 2.5; rd < 360.0; rd += 10.0) {
    const double r = deg_to_rad(rd);
    const double exact = fin_set_loads(in.fins, in.flow.at(m, a), m, r, c).roll_moment;
    err_lin = std::max(err_lin, std::abs(t.lookup(m, a, r, c).roll_moment - exact));
    err_cub = std::max(err_cub, std::abs(t.lookup_smooth_roll(m, a, r, c).roll_moment - exact));
  }
  RecordProperty("roll_error_linear", std::to_string(err_lin));
  RecordProperty("roll_error_cubic", std::to_string(err_cub));
  EXPECT_LE(err_cub, err_lin);
}

TEST(AeroTable, FileIsReusedOnlyWhenEverythingMatches) {
  const auto path = (std::filesystem::temp_directory_path() / "spinfin_test_aero_table.bin").string();
  std::filesystem::remove(path);
  TableInputs in = synthetic_inputs();
  TableGrid g = small_grid();
  g.mach = {8.0};
  bool reused = true;
  const AeroTable a = AeroTable::load_or_build(path, in, g, 2, &reused);
  EXPECT_FALSE(reused);
  const AeroTable b = AeroTable::load_or_build(path, in, g, 2, &reused);
  EXPECT_TRUE(reused);
  EXPECT_EQ(a.hash(), b.hash());
  EXPECT_EQ(a.lookup(8.0, 0.1, 0.2, 0.03).roll_moment, b.lookup(8.0, 0.1, 0.2, 0.03).roll_moment);
  // Any change to what produced the table invalidates the file.
  in.fins.fins[2].area_fraction = 0.02;
  EXPECT_FALSE(AeroTable::load(path, AeroTable::hash_of(in, g)).has_value());
  TableInputs wedge = synthetic_inputs();
  wedge.options.windward = WindwardModel::wedge;
  EXPECT_NE(AeroTable::hash_of(wedge, g), AeroTable::hash_of(synthetic_inputs(), g));
  g.roll_count = 36;
  EXPECT_NE(AeroTable::hash_of(synthetic_inputs(), g), a.hash());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace spinfin::fins

#include "engine/fins/body_surface_flow.hpp"

namespace spinfin::fins {
namespace {

// Max error / range of C_l, C_m, C_n at cell centres, Mach 9 between the 8 and 10 nodes.
std::array<double, 3> paper_grid_error(const TableInputs& in, const AeroTable& t, double alpha_max_deg) {
  ErrorTracker e;
  const double mach = 9.0;
  for (double a = 0.5; a < alpha_max_deg; a += 2.0) {
    const RollFlow flow = in.flow.at(mach, deg_to_rad(a));
    for (double c = -7.0; c < 8.0; c += 2.0)
      for (double r = 2.5; r < 360.0; r += 20.0)
        e.add(fin_set_loads(in.fins, flow, mach, deg_to_rad(r), deg_to_rad(c), in.options),
              t.lookup(mach, deg_to_rad(a), deg_to_rad(r), deg_to_rad(c)));
  }
  const TableError r = e.relative();
  return {r.cl, r.cm, r.cn};
}

TEST(AeroTable, PaperGridErrorWithTheBodyModel) {
  // The paper's blunt four-fin vehicle (10 deg, eta 0.25) with the real surface flow, on the
  // spacing of the default `spinfin table` grid (1 deg alpha, 2 deg cant, 5 deg roll), Mach 8
  // and 10: multilinear error at cell centres against direct evaluation (figures in
  // docs/fins.md). Conical model, alpha 0-14 deg: bound 3% of each coefficient's range. Default
  // (planar shock) model: bound 3% over alpha 0-8 deg, where the windward fin stays clear of
  // its detachment (cross-flow ~ 4 alpha on the blunt cone); over 0-14 deg it reaches the steep
  // last degrees before detachment and the error is recorded only.
  Fin f;
  f.area_fraction = 0.01;
  f.roll_arm = 0.5;
  f.axial_arm = 0.78;
  TableInputs in;
  in.vehicle_identity = "paper blunt four-fin (test)";
  in.fins = four_fin(f);
  BodyFlowOptions o;
  o.cone_table = test::shared_cones();
  in.flow = body_surface_flow(body::make_sphere_cone(deg_to_rad(10.0), 0.25, 0.2), in.fins, o);
  TableGrid g;
  g.mach = {8.0, 10.0};
  for (int a = 0; a <= 14; ++a) g.alpha.push_back(deg_to_rad(a));
  for (int c = -8; c <= 8; c += 2) g.cant.push_back(deg_to_rad(c));
  const AeroTable t = AeroTable::build(in, g, 2);
  const auto attached = paper_grid_error(in, t, 8.0);
  const auto full = paper_grid_error(in, t, 14.0);
  TableInputs conical = in;
  conical.options.windward = WindwardModel::conical;
  const auto cone = paper_grid_error(conical, AeroTable::build(conical, g, 2), 14.0);
  const char* names[3] = {"cl", "cm", "cn"};
  for (int k = 0; k < 3; ++k) {
    RecordProperty(std::string("default_alpha_0_8_max_error_") + names[k] + "_over_range", std::to_string(attached[k]));
    RecordProperty(std::string("default_alpha_0_14_max_error_") + names[k] + "_over_range", std::to_string(full[k]));
    RecordProperty(std::string("conical_alpha_0_14_max_error_") + names[k] + "_over_range", std::to_string(cone[k]));
    EXPECT_LT(attached[k], 0.03) << names[k];
    EXPECT_LT(cone[k], 0.03) << names[k];
  }
}

}  // namespace
}  // namespace spinfin::fins
