#pragma once
// DIR/most-likely-draws.json of a study with random draws (monte_carlo, latin_hypercube, sobol;
// not nested): for each yes/no outcome (lock_in, alpha_divergence, ...) the row where it is true
// whose parameters are the most likely combination, i.e. nearest the origin in standard-normal
// space (each parameter through Distribution::standard_normal; the "design point" of reliability
// analysis, Hasofer & Lind 1974): the tolerance combination to guard against first.
//
//   {"lock_in": {"sample": 523, "distance_sigma": 1.84, "rows_with_outcome": 138, "lock_in_status": "ok",
//                "rows": 1000,
//                "parameters": {"cg_offset_y_m": {"value": 0.0041, "sigma": 1.56}, ...},
//                "command": "spinfin sample DIR --index 523 --out DIR/sample-523"}, ...}
//
// An outcome true in no row has "sample": null. Rows whose parameters fall outside their
// distribution (never, for draws) are skipped. Read from results.csv itself: the same bytes for
// any thread count, resume or merge.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/spec/spec.hpp"

namespace spinfin::studies {

inline constexpr const char* kMostLikelyDrawsFile = "most-likely-draws.json";

// True for the studies that get the file: random draws, not nested, at least one yes/no output.
bool has_most_likely_draws(const Study& study);

// The document above, from DIR/results.csv (complete). Throws OutputDirError when it is
// missing, incomplete or not this study's.
nlohmann::ordered_json most_likely_draws(const Study& study, const std::filesystem::path& dir);

// Replaces DIR/most-likely-draws.json with most_likely_draws(study, dir).
void write_most_likely_draws(const Study& study, const std::filesystem::path& dir);

// The terminal's line for the lock-in draw: "most likely lock_in draw: sample 523, 1.84 sigma
// from the centre (cg_offset_y_m 0.0041 (+1.56 sigma), ...); ...; re-fly: spinfin sample ...",
// none when no row locked in (the file holds every outcome).
std::vector<std::string> most_likely_draw_lines(const nlohmann::ordered_json& draws);

}  // namespace spinfin::studies
