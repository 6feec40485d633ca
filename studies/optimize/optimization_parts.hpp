#pragma once
// The parts of an optimization file parsed outside optimization_spec.cpp (used only there).
#include <nlohmann/json.hpp>

#include "studies/optimize/optimization_spec.hpp"

namespace spinfin::studies {

// "objective" and "constraints" -> spec.terms, settings.objective, settings.constraints
// (optimization_terms.cpp); needs spec.samples parsed.
void parse_terms(const nlohmann::json& doc, OptimizationSpec& spec);
void resolved_terms(const OptimizationSpec& spec, const nlohmann::json& doc, nlohmann::json& resolved);

// "algorithm", "stop", "multistart", "constraint_tolerance" -> settings (optimization_settings.cpp);
// needs the terms parsed (whether there are constraints).
void parse_settings(const nlohmann::json& doc, OptimizationSpec& spec);
void resolved_settings(const OptimizerSettings& settings, nlohmann::json& resolved);

// A constraint with "probability_max" -> its Term (chance_<output>) and bound (optimization_chance.cpp).
MetricBound parse_chance_constraint(const nlohmann::json& c, const std::string& ptr, OptimizationSpec& spec);
// "chance" (stages, target_fraction, stratify, certificate) -> spec.chance, after the terms;
// refuses chance constraints without a monte_carlo sample set, and "chance" without them.
void parse_chance(const nlohmann::json& doc, OptimizationSpec& spec);
void resolved_chance(const OptimizationSpec& spec, nlohmann::json& resolved);

// A constraint with "over": "worst_case" -> its Term (worst_case_<output>) and bound, and the
// top-level "worst_case" (the inner search) -> spec.worst_case (optimization_worst_case.cpp).
MetricBound parse_worst_case_constraint(const nlohmann::json& c, const std::string& ptr, OptimizationSpec& spec);
void parse_worst_case(const nlohmann::json& doc, OptimizationSpec& spec);
void resolved_worst_case(const OptimizationSpec& spec, nlohmann::json& resolved);

// The value of a design output on a candidate document (its vehicle's fins); throws
// std::invalid_argument when the document has no vehicle description.
double design_output_value(DesignOutput d, const nlohmann::json& candidate);

}  // namespace spinfin::studies
