#pragma once
// A study's `design` object (used by spec.cpp): the design spec, a nested design's `inner`
// sample set (its design, parameters and summary options), the checks that need both levels
// (zip lengths, sizes), and the design part of the resolved study.
#include <string>

#include <nlohmann/json.hpp>

#include "studies/spec/spec.hpp"
#include "studies/spec/spec_parameters.hpp"

namespace spinfin::studies {

// `doc["design"]` (absent: a grid). The key `inner` is left to parse_inner.
DesignSpec parse_design(const nlohmann::json& doc);

// `doc["design"]["inner"]`, when present: its design and parameters (pointers under
// /design/inner). `ctx` is the outer parameters' context; the inner design type replaces its own.
std::optional<InnerDesign> parse_inner(const nlohmann::json& doc, const ParameterContext& ctx);

// The inner set's summary options (`quantiles`, `worst`), checked against the study's selected
// outputs: the worst output must be a selected numeric output (default: the first one, largest
// worst). Needs s.outputs (and the evaluator, for which outputs are yes/no).
void parse_inner_summary(const nlohmann::json& doc, Study& s);

// Zip designs' equal lengths and the sample count of each level and of their product (a study of
// at most kMaxSamples; a Latin hypercube's strata within kMaxTableBytes).
void check_design(const Study& s);

// The resolved form of one parameter and of the whole `design` (with `inner`).
nlohmann::json resolved_parameter(const Parameter& p, DesignType design);
nlohmann::json resolved_design(const Study& s);

// summary.csv column suffix of a quantile: 0.05 -> "q05", 0.5 -> "q50", 0.975 -> "q97_5".
std::string quantile_name(double q);

}  // namespace spinfin::studies
