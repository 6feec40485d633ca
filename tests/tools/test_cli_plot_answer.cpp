// `spinfin plot` pictures that show the answer (issue 13 item 6): the lock-in map's default heat
// maps of the lock-in fraction, a nested study's P(outcome) from summary.csv with its Wilson
// interval, Monte Carlo outcome fractions with their intervals, and the chosen-axes options
// --x / --y / --color / --facet with their one-line errors.
//
// "Drawn" is checked on the pixels: a heat map's cells are flat colours of thousands of pixels
// each (flat_colours), the value 1 of the fraction scale is RdYlBu_r's darkest red #a50026 and 0
// its darkest blue #313695 (matplotlib's colormap table); a series of colour Ck is pixels of
// that colour. The study folders are written by hand (made-up values, as in test_cli_plot.cpp)
// except the nested one, which the test-only `sleep` kind computes in well under a second.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/support/plot_folder.hpp"
#include "tests/support/png.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

namespace fs = std::filesystem;

const char* const kLockedIn = "#a50026";    // RdYlBu_r at 1: every row of the cell locked in
const char* const kNotLockedIn = "#313695";  // RdYlBu_r at 0: none
// One yes/no row per cell: two categorical colours, not a 0-1 scale (issue 29).
const char* const kYes = "#d73027";
const char* const kNo = "#4575b4";
const char* const kC0 = "#1f77b4";
const char* const kC1 = "#ff7f0e";
const char* const kC2 = "#2ca02c";
constexpr std::size_t kCellPixels = 3000;  // a heat-map cell of these figures is ~8000 pixels

// A lock-in-map-like grid: fin_count (3) x cant (4) x trim (2) x cg offset (2), lock_in where
// cant < fin_count * (trim + cg) / 2, so that over the two trims (and two CG offsets) a cell
// holds 0, 1/4, 1/2, ... of its rows locked in. One row not ok (outside_table).
void write_lock_in_grid(const PlotFolder& f) {
  f.write_study(R"({"name": "lock-in-grid", "kind": "trajectory", "design": {"type": "grid"},
    "parameters": [{"path": "vehicle.fin_count", "values": [2, 3, 4]},
                   {"path": "initial.cant_deg", "values": [1, 2, 4, 8]},
                   {"path": "vehicle.trim_angle_deg", "values": [0.5, 1.5]},
                   {"path": "vehicle.cg_offset_y_over_d", "values": [1, 2]}],
    "outputs": ["peak_alpha_deg", "lock_in", "alpha_divergence", "lock_in_margin"]})");
  std::string csv = "sample,fin_count,cant_deg,trim_angle_deg,cg_offset_y_over_d,peak_alpha_deg,lock_in,"
                    "alpha_divergence,lock_in_margin,status,message\n";
  int k = 0;
  for (int n : {2, 3, 4})
    for (double cant : {1.0, 2.0, 4.0, 8.0})
      for (double trim : {0.5, 1.5})
        for (double cg : {1.0, 2.0}) {
          const double margin = cant - n * (trim + cg) / 2;
          const bool lock = margin < 0;
          csv += std::to_string(k) + "," + std::to_string(n) + "," + g(cant) + "," + g(trim) + "," + g(cg) + "," +
                 g(lock ? 9 : 2 + 0.1 * cant) + "," + (lock ? "true" : "false") + "," +
                 (margin < -3 ? "true" : "false") + "," + g(margin) + (k == 5 ? ",outside_table,\n" : ",ok,\n");
          ++k;
        }
  f.write("results.csv", csv);
}

TEST_F(PlotFolder, LockInGridDefaultsToHeatMapsOfTheLockInFraction) {
  write_lock_in_grid(*this);
  // plot.png: the design (cant, 4 values, x; fin_count, y), each cell the fraction of its 4 flights
  // over the asymmetries (trim x CG offset) that lock in; plot-asymmetries.png: one panel per
  // asymmetry, one flight per cell; then alpha_divergence, then the numeric outputs.
  expect_pngs(dir(), {dir() + "/plot.png", dir() + "/plot-asymmetries.png", dir() + "/plot-alpha_divergence.png",
                      dir() + "/plot-peak_alpha_deg.png", dir() + "/plot-lock_in_margin.png"},
              {"case: lock-in-grid", "48 rows", "1 not ok: 1 outside_table"});
  const PngImage design = read_png(dir_ / "plot.png");
  // Thresholds n (trim + cg) / 2 over the four asymmetries: cant 1 locks in on all 4 for every n,
  // cant 8 on none; n = 2 at cant 2 on 3 of 4, n = 3 at cant 4 on 1 of 4, n = 4 at cant 4 on 3.
  EXPECT_GT(pixels_of_colour(design, kLockedIn, 6), 4 * kCellPixels) << "five designs lock in on every asymmetry";
  EXPECT_GT(pixels_of_colour(design, kNotLockedIn, 6), 3 * kCellPixels) << "four designs on none";
  EXPECT_GE(flat_colours(design, kCellPixels), 4u) << "0, 1/4, 3/4 and 1";
  EXPECT_LT(pixels_of_colour(design, kYes, 6), kCellPixels / 10) << "no cell in a yes/no colour: fractions";
  EXPECT_NE(png_text(dir_ / "plot.png", "Description")
                .find("each cell over all 4 combinations of trim angle (deg), cg offset y over d (the asymmetries)"),
            std::string::npos)
      << png_text(dir_ / "plot.png", "Description");
  const PngImage png = read_png(dir_ / "plot-asymmetries.png");
  EXPECT_GT(pixels_of_colour(png, kYes, 6), 2 * kCellPixels) << "locked-in cells";
  EXPECT_GT(pixels_of_colour(png, kNo, 6), 2 * kCellPixels) << "cells without lock-in";
  EXPECT_EQ(pixels_of_colour(png, "#fffebe", 6), 0u) << "no in-between colour where each cell holds one row";

  // One facet only: the cells take the fraction over the other two values of the CG offset, the
  // fractions 0, 1/2 and 1 each a flat colour of their own (at trim 1.5, n = 3, cant 4 the margin
  // 4 - 3 (1.5 + cg) / 2 is +0.25 for cg 1 and -1.25 for cg 2).
  const std::string one = dir() + "/facet.png";
  expect_pngs(dir() + " --facet trim_angle_deg --out " + one, {one}, {"each cell: fraction true over up to 2 rows"});
  const PngImage facet = read_png(one);
  EXPECT_GE(flat_colours(facet, kCellPixels), 3u) << "0, 1/2 and 1";
  EXPECT_GT(pixels_of_colour(facet, kLockedIn, 6), kCellPixels);
  // Wrong code that still drew the last row per cell would show no cell at 1/2 (#fffebe).
  EXPECT_GT(pixels_of_colour(facet, "#fffebe", 6), kCellPixels) << "a cell half locked in";
}

// Discrete parameters are categorical axes with one tick per value flown (a study over 3, 4 and 6
// fins drew ticks at 3.5, 4.5, ... as if 5 and 7 had been flown), and the signed lock-in margin is
// drawn on a diverging norm centred on 0, where its sign (the answer) changes: read off the figure
// objects (tools/report/figure_facts.py), not the pixels.
TEST_F(PlotFolder, DiscreteParametersAreCategoricalAxesAndMarginsCentredOnZero) {
  write_study(R"({"name": "fin-grid", "kind": "trajectory", "design": {"type": "grid"},
    "parameters": [{"path": "vehicle.fin_count", "values": [3, 4, 6]},
                   {"path": "initial.cant_deg", "values": [1, 2, 4, 8]}],
    "outputs": ["lock_in", "lock_in_margin"]})");
  std::string csv = "sample,fin_count,cant_deg,lock_in,lock_in_margin,status,message\n";
  int k = 0;
  for (int n : {3, 4, 6})
    for (double cant : {1.0, 2.0, 4.0, 8.0}) {
      const double margin = 0.3 * cant - 0.2 * n;
      csv += std::to_string(k++) + "," + std::to_string(n) + "," + g(cant) + "," + (margin < 0 ? "true" : "false") + "," +
             g(margin) + ",ok,\n";
    }
  write("results.csv", csv);
  const CliResult r = run_command("/usr/bin/python3 " + source_path("tools/report/figure_facts.py") + " " + dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto facts = nlohmann::json::parse(r.out);
  ASSERT_GE(facts.size(), 2u) << r.out;
  const auto& lock_in = facts[0]["panels"][0];
  EXPECT_EQ(lock_in["xticks"], nlohmann::json::array({"1", "2", "4", "8"})) << r.out;
  EXPECT_EQ(lock_in["yticks"], nlohmann::json::array({"3", "4", "6"})) << r.out;
  EXPECT_EQ(lock_in["norm"], "BoundaryNorm") << "a yes/no outcome: two categorical colours";
  bool margin_seen = false;
  for (const auto& f : facts)
    if (f["name"] == "lock_in_margin") {
      margin_seen = true;
      EXPECT_EQ(f["panels"][0]["norm"], "TwoSlopeNorm") << r.out;
      EXPECT_EQ(f["panels"][0]["vcenter"], 0.0);
      EXPECT_EQ(f["panels"][0]["yticks"], nlohmann::json::array({"3", "4", "6"}));
    }
  EXPECT_TRUE(margin_seen) << r.out;
}

// A heat map hatches a cell only where the outcome it shows was decided outside the model
// (its own lock_in_status), not where the flight met a flag later (the row's status). Every row
// here is flagged (leeward_expansion_limit) after its decision; in the second folder one cell's
// lock-in was decided under the flag. Hatching is drawn in grey 0.3 (#4d4d4d).
TEST_F(PlotFolder, HeatMapHatchesOnlyOutcomesDecidedOutsideTheModel) {
  const auto folder = [&](bool one_untrusted) {
    write_study(R"({"name": "trust-grid", "kind": "trajectory", "design": {"type": "grid"},
      "parameters": [{"path": "vehicle.fin_count", "values": [2, 3, 4]},
                     {"path": "initial.cant_deg", "values": [1, 2, 4, 8]}],
      "outputs": ["lock_in", "lock_in_status"]})");
    std::string csv = "sample,fin_count,cant_deg,lock_in,lock_in_status,status,message\n";
    int k = 0;
    for (int n : {2, 3, 4})
      for (double cant : {1.0, 2.0, 4.0, 8.0}) {
        const bool decided_outside = one_untrusted && k == 5;
        csv += std::to_string(k) + "," + std::to_string(n) + "," + g(cant) + "," + (cant < n ? "true" : "false") + "," +
               (decided_outside ? "leeward_expansion_limit" : "ok") + ",leeward_expansion_limit,later\n";
        ++k;
      }
    write("results.csv", csv);
    const CliResult r = run_cli("plot " + dir() + " --out " + dir() + "/trust.png");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return read_png(dir_ / "trust.png");
  };
  const std::size_t trusted = pixels_of_colour(folder(false), "#4d4d4d", 8);
  const std::size_t one = pixels_of_colour(folder(true), "#4d4d4d", 8);
  // Antialiased text has a few hundred pixels near that grey (378 measured); one hatched cell
  // (the cells are categorical, one equal cell per value) adds about 4200, all twelve (hatching
  // by the rows' status) about 50000.
  EXPECT_GT(one, trusted + 500) << "the one cell decided outside the model is hatched";
  EXPECT_LT(one, trusted + 8000) << "only that cell";
  EXPECT_NE(png_text(dir() + "/trust.png", "Description").find("1 outcomes decided outside the model"), std::string::npos)
      << png_text(dir() + "/trust.png", "Description");
}

TEST_F(PlotFolder, ChosenAxesColourAndFacets) {
  write_lock_in_grid(*this);
  const auto run = [&](const std::string& options, const std::string& file) {
    const std::string out = dir() + "/" + file;
    const CliResult r = run_cli("plot " + dir() + " " + options + " --out " + out);
    EXPECT_EQ(r.exit_code, 0) << options << ": " << r.err;
    EXPECT_EQ(lines_of(r.out), std::vector<std::string>{out}) << options;
    // One progress line per figure on stderr.
    EXPECT_EQ(lines_of(r.err), std::vector<std::string>{"spinfin plot: figure 1 of 1: " + out}) << options;
    return read_png(out);
  };
  // --x with --y an output: one series; --color splits it into one series per fin count.
  const PngImage plain = run("--x cant_deg --y peak_alpha_deg", "xy.png");
  const PngImage coloured = run("--x cant_deg --y peak_alpha_deg --color fin_count", "xyc.png");
  EXPECT_GT(pixels_of_colour(plain, kC0), 300u);
  EXPECT_LT(pixels_of_colour(plain, kC1) + pixels_of_colour(plain, kC2), 100u) << "one series without --color";
  for (const char* c : {kC0, kC1, kC2}) EXPECT_GT(pixels_of_colour(coloured, c), 300u) << c;
  // --facet: a panel per trim value (two), side by side.
  const PngImage faceted = run("--x cant_deg --y peak_alpha_deg --facet trim_angle_deg", "xyf.png");
  EXPECT_GT(faceted.width, plain.width * 3 / 2) << plain.width << " -> " << faceted.width;
  EXPECT_GT(pixels_of_colour(faceted, kC0), 2 * pixels_of_colour(plain, kC0) * 3 / 4) << "data in both panels";
  // --x and --y both parameters: a heat map of --color (a viridis scale over lock_in_margin, whose
  // cells are many different values: many flat colours).
  const PngImage heat = run("--x cant_deg --y fin_count --color lock_in_margin --facet cg_offset_y_over_d", "heat.png");
  EXPECT_GE(flat_colours(heat, kCellPixels / 2), 8u);
  // --x alone on a grid with an outcome: the lock-in heat map with that parameter on x (and the
  // parameter with most values, cant, on y), the cells' fraction over the other parameters.
  const PngImage x_only = run("--x trim_angle_deg", "x.png");
  EXPECT_GE(flat_colours(x_only, kCellPixels), 3u);
  EXPECT_GT(pixels_of_colour(x_only, kLockedIn, 6), kCellPixels);

  // Bad columns: exit 2, one line naming the option, the value and the columns allowed.
  const auto refused = [&](const std::string& options, const std::vector<std::string>& parts) {
    const CliResult r = run_cli("plot " + dir() + " " + options);
    EXPECT_EQ(r.exit_code, 2) << options;
    EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
    EXPECT_EQ(r.err.rfind("spinfin plot: error: ", 0), 0u) << r.err;
    for (const auto& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << options << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  };
  refused("--x nope", {"--x nope: no such column", "allowed: ", "cant_deg", "peak_alpha_deg"});
  refused("--y nope --x cant_deg", {"--y nope: no such column", "fin_count"});
  refused("--color nope", {"--color nope: no such column", "status"});
  refused("--facet nope", {"--facet nope: no such column", "trim_angle_deg"});
  refused("--x status", {"--x status: not a numeric column", "numeric columns: ", "lock_in_margin"});
  refused("--y message --x cant_deg", {"--y message: not a numeric column"});
  refused("--facet lock_in_margin", {"--facet lock_in_margin: ", "distinct values, at most 16 panels"});
  refused("--x cant_deg --y fin_count --color status", {"--color status: not a numeric column"});
  EXPECT_FALSE(fs::exists(dir_ / "plot.png"));
}

TEST_F(PlotFolder, ChosenAxesOfAFlightAreTrajectoryColumns) {
  const std::string fly = dir() + "/fly";
  ASSERT_EQ(run_cli("fly " + source_path("configs/scenarios/linear-reentry-demo.json") + " --out " + fly).exit_code, 0);
  // alpha against Mach: one line in row order (time), no "mean of the rows" note.
  const std::string path = dir() + "/mach.png";
  expect_pngs(fly + " --x mach --y alpha_total_deg --out " + path, {path}, {"case: fly (flight)"});
  EXPECT_GT(pixels_of_colour(read_png(path), kC0), 400u);
  EXPECT_EQ(png_text(path, "Description").find("mean of the rows"), std::string::npos);
  const CliResult bad = run_cli("plot " + fly + " --y nope");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--y nope: no such column (allowed: time_s, altitude_m"), std::string::npos) << bad.err;
}

TEST_F(PlotFolder, NestedStudyDrawsTheProbabilityFromSummaryCsv) {
  // A real nested study of the test-only `sleep` kind: outer threshold (5) x sleep_ms (2), inner
  // 60 normal draws of x; x_above (x > threshold) has P = 1 - Phi(threshold): 0.84 ... 0.16.
  std::ofstream(dir_ / "nested.json") << R"({"name": "nested-mini", "kind": "sleep",
    "base": {"x": 0, "threshold": 0, "sleep_ms": 0},
    "parameters": [{"path": "threshold", "values": [-1, -0.5, 0, 0.5, 1]}, {"path": "sleep_ms", "values": [0, 0.0001]}],
    "design": {"type": "grid", "inner": {"type": "monte_carlo", "samples": 60, "seed": 3,
      "parameters": [{"path": "x", "distribution": {"type": "normal", "mean": 0, "std": 1}}]}}})";
  const std::string out = dir() + "/nested";
  const CliResult study = run_cli_with_env("SPINFIN_TEST_EVALUATORS=1", "study " + dir() + "/nested.json --out " + out +
                                                                            " --quiet");
  ASSERT_EQ(study.exit_code, 0) << study.err;
  ASSERT_TRUE(fs::exists(out + "/summary.csv"));
  // Heat map of P(x_above) over threshold x sleep_ms, then its curves with the Wilson band, then
  // the mean of x_squared with its quantile band.
  expect_pngs(out, {out + "/plot.png", out + "/plot-x_above_probability.png", out + "/plot-mean_x_squared.png"},
              {"case: nested-mini", "from summary.csv: one row per outer point, 60 inner samples each"});
  const PngImage heat = read_png(out + "/plot.png");
  // Five thresholds, five different probabilities (the same at both sleep_ms: common random numbers).
  EXPECT_GE(flat_colours(heat, kCellPixels), 5u);
  const PngImage curves = read_png(out + "/plot-x_above_probability.png");
  // The Wilson bands, one per sleep_ms (C0, then C1 at alpha 0.2): the same draws give the same
  // interval, so C1's band lies on C0's, (255, 127, 14) x 0.2 over (210, 228, 240): #dacfc2.
  EXPECT_GT(pixels_of_colour(curves, "#dacfc2", 4), 5000u) << "the interval bands";
  EXPECT_NE(png_text(out + "/plot-x_above_probability.png", "Description")
                .find("shaded: P(x_above) between x_above_probability_low and x_above_probability_high"),
            std::string::npos);
  // Options name summary.csv columns, or an outcome for its probability.
  const std::string chosen = out + "/chosen.png";
  expect_pngs(out + " --x threshold --y x_above --out " + chosen, {chosen},
              {"shaded: P(x_above) between x_above_probability_low"});
}

// A nested study's P(lock-in) cell says, where some of its lock-ins were decided outside the
// model, how many of its flights decided it in valid flow (summary.csv lock_in_decided_ok of
// lock_in_decided_ok + lock_in_decided_not_ok); a cell decided wholly in valid flow says nothing
// more. Read off the figure's texts (tools/report/figure_facts.py).
TEST_F(PlotFolder, NestedCellsSayHowManyOutcomesWereDecidedInValidFlow) {
  write_study(R"({"name": "nested-valid", "kind": "trajectory", "parameters": [
      {"path": "vehicle.fin_count", "values": [2, 3]}, {"path": "initial.cant_deg", "values": [1, 8]}],
    "design": {"type": "grid", "inner": {"type": "monte_carlo", "samples": 4, "seed": 1, "parameters": [
      {"path": "vehicle.trim_angle_deg", "distribution": {"type": "uniform", "min": 0, "max": 1}}]}}})");
  std::string rows = "sample,outer_sample,inner_sample,fin_count,cant_deg,trim_angle_deg,lock_in,lock_in_status,status,message\n";
  for (int k = 0; k < 16; ++k)
    rows += std::to_string(k) + "," + std::to_string(k / 4) + "," + std::to_string(k % 4) + "," + (k < 8 ? "2" : "3") + "," +
            (k % 8 < 4 ? "1" : "8") + ",0.5," + (k % 8 < 4 ? "true" : "false") + "," + (k == 1 ? "vacuum_limit" : "ok") +
            ",ok,\n";
  write("results.csv", rows);
  write("summary.csv",
        "outer_sample,fin_count,cant_deg,inner_samples,lock_in_count,lock_in_decided_ok,lock_in_decided_not_ok,"
        "lock_in_probability,lock_in_probability_low,lock_in_probability_high\n"
        "0,2,1,4,4,3,1,1,0.51,1\n1,2,8,4,0,4,0,0,0,0.49\n2,3,1,4,4,4,0,1,0.51,1\n3,3,8,4,0,4,0,0,0,0.49\n");
  const CliResult r = run_command("/usr/bin/python3 " + source_path("tools/report/figure_facts.py") + " " + dir());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto texts = nlohmann::json::parse(r.out)[0]["panels"][0]["texts"];
  ASSERT_EQ(texts.size(), 4u) << r.out;
  std::size_t with_validity = 0;
  for (const auto& t : texts) {
    const std::string text = t.get<std::string>();
    if (text.find("valid") == std::string::npos) continue;
    ++with_validity;
    EXPECT_EQ(text, "1.00\n[0.51, 1.00]\n3 of 4 valid");
  }
  EXPECT_EQ(with_validity, 1u) << r.out;
}

TEST_F(PlotFolder, MonteCarloOutcomeFractionCarriesItsWilsonInterval) {
  write_study(R"({"name": "mc-mini", "kind": "trajectory", "design": {"type": "monte_carlo", "samples": 40, "seed": 1},
    "parameters": [{"path": "vehicle.trim_angle_deg", "distribution": {"type": "uniform", "min": 0, "max": 1}}],
    "outputs": ["peak_alpha_deg", "lock_in"]})");
  std::string csv = "sample,trim_angle_deg,peak_alpha_deg,lock_in,status,message\n";
  for (int k = 0; k < 40; ++k) {  // 10 of 40 locked in; one row without a value
    const double trim = (k + 0.5) / 40;
    csv += std::to_string(k) + "," + g(trim) + "," + (k == 39 ? ",,error,failed\n" :
           g(2 + 5 * trim) + "," + (k % 4 == 0 ? "true" : "false") + ",ok,\n");
  }
  write("results.csv", csv);
  // 10 of 39 rows with a value. Wilson (1927): centre (p + z^2/2n) / (1 + z^2/n), half width
  // z / (1 + z^2/n) * sqrt(p (1 - p) / n + z^2 / 4n^2), z = 1.959964.
  const double n = 39, p = 10 / n, z = 1.959963984540054;
  const double centre = (p + z * z / (2 * n)) / (1 + z * z / n);
  const double half = z / (1 + z * z / n) * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n));
  std::ostringstream interval;
  interval.setf(std::ios::fixed);
  interval.precision(1);
  interval << "95% Wilson interval " << 100 * (centre - half) << "-" << 100 * (centre + half) << "%";
  EXPECT_EQ(interval.str(), "95% Wilson interval 14.6-41.1%");  // the closed form, by hand
  expect_pngs(dir(), {dir() + "/plot.png"}, {"lock in: true in 10 of 39 rows with a value (25.6%, " + interval.str()});
  // --x alone on a sampled design: a histogram of x, stacked by --color.
  const std::string hist = dir() + "/hist.png";
  expect_pngs(dir() + " --x peak_alpha_deg --color lock_in --out " + hist, {hist});
  const PngImage png = read_png(hist);
  EXPECT_GT(pixels_of_colour(png, kC0, 6), 2000u) << "lock_in false bars";
  EXPECT_GT(pixels_of_colour(png, "#d62728", 6), 500u) << "lock_in true bars";
}

}  // namespace
}  // namespace spinfin::test
