#include "studies/optimize/best_design.hpp"

#include <cmath>

#include "spinfin/version.hpp"
#include "studies/aggregate/aggregate.hpp"
#include "studies/aggregate/likely_draw.hpp"
#include "studies/aggregate/outcome_trust.hpp"
#include "studies/design/design.hpp"
#include "studies/optimize/optimization_parts.hpp"
#include "studies/output/csv.hpp"
#include "studies/run/runner.hpp"
#include "studies/scenario/vehicle_json.hpp"
#include "studies/spec/hash.hpp"

namespace spinfin::studies {

namespace {

using Json = nlohmann::ordered_json;

Json number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

Json variables_json(const OptimizerSettings& s, const std::vector<double>& x) {
  Json j = Json::object();
  for (std::size_t i = 0; i < x.size(); ++i) j[s.variables[i].name] = x[i];
  return j;
}

std::optional<std::size_t> output_index(const std::vector<OutputColumn>& outputs, const std::string& name) {
  for (std::size_t k = 0; k < outputs.size(); ++k)
    if (outputs[k].name == name) return k;
  return std::nullopt;
}

// How many of `rows` locked in, when the kind has a lock_in output: {any, samples, of,
// probability, wilson_95, decided_ok (rows whose lock-in, true or false, was decided in valid
// flow: studies/aggregate/outcome_trust.hpp)}.
std::optional<Json> lock_in_json(const OptimizationSpec& spec, const std::vector<Row>& rows) {
  const auto outputs = spec.evaluator->outputs();
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    if (outputs[k].name != "lock_in") continue;
    std::uint64_t locked = 0, decided_ok = 0;
    const auto status_columns = decision_status_columns(outputs);
    for (const Row& row : rows) {
      locked += row.values[k] > 0.5 ? 1 : 0;
      decided_ok += studies::decided_ok(row, status_columns, k) ? 1 : 0;
    }
    if (rows.empty()) return std::nullopt;
    const ProportionInterval w = wilson_interval(locked, rows.size());
    return Json{{"any", locked > 0}, {"samples", locked}, {"of", rows.size()},
                {"probability", static_cast<double>(locked) / static_cast<double>(rows.size())}, {"wilson_95", {w.low, w.high}},
                {"decided_ok", decided_ok}};
  }
  return std::nullopt;
}

// The sample set seen by one design: how many samples locked in (when the kind says), and the
// worst sample's row.
void add_samples(const OptimizationSpec& spec, const StudyProblem& problem, const Record& r, Json& j) {
  if (!spec.samples || spec.chance) return;  // a chance-constrained run reports its certificate's draws instead
  const StudyProblem::Samples s = problem.samples(r.case_index, r.x);
  const auto outputs = spec.evaluator->outputs();
  const auto names = problem.metric_names();
  j["samples"] = s.rows.size();
  if (auto l = lock_in_json(spec, s.rows)) j["lock_in"] = *l;
  if (const auto k = output_index(outputs, "lock_in")) {  // the tolerance combination to guard against first
    std::vector<bool> locked;
    for (const Row& row : s.rows) locked.push_back(row.values[*k] > 0.5);
    j["most_likely_lock_in"] = most_likely_draw_json(spec.samples->parameters, s.values, locked);
  }
  for (std::size_t m = 0; m < names.size(); ++m) {
    if (names[m] != "worst_sample" || !std::isfinite(r.result.metrics[m])) continue;
    const auto i = static_cast<std::size_t>(r.result.metrics[m]);
    Json w = {{"index", i}, {"parameters", Json::object()}, {"outputs", Json::object()}};
    for (std::size_t p = 0; p < spec.samples->parameters.size(); ++p)
      w["parameters"][spec.samples->parameters[p].column] = Json::parse(s.values[i][p].dump());
    for (std::size_t k = 0; k < outputs.size(); ++k) {
      const auto status = outputs[k].status ? status_of_value(s.rows[i].values[k]) : std::nullopt;
      w["outputs"][outputs[k].name] = status ? Json(std::string(status_name(*status))) : number(s.rows[i].values[k]);
    }
    w["status"] = status_name(s.rows[i].status);
    w["message"] = s.rows[i].message;
    j["worst_sample"] = w;
  }
}

Json design_json(const OptimizationSpec& spec, const StudyProblem& problem, const Record& r) {
  const OptimizerSettings& s = spec.settings;
  const auto names = problem.metric_names();
  Json j;
  if (spec.has_cases) j["case"] = {{spec.case_column(), Json::parse(spec.case_values[r.case_index].dump())}};
  j["feasible"] = r.assessment.feasible;
  j["start"] = r.start;
  j["evaluation"] = r.evaluation;
  j["variables"] = variables_json(s, r.x);
  j["objective"] = number(r.assessment.objective);
  j["constraints"] = Json::array();
  for (std::size_t c = 0; c < s.constraints.size(); ++c) {
    const MetricBound& b = s.constraints[c];
    j["constraints"].push_back({{"column", names[b.metric]}, {b.lower ? "min" : "max", b.bound},
                                {"value", number(r.result.metrics[b.metric])},
                                {"satisfied", !r.assessment.failed && r.assessment.constraint_values[c] <= s.constraint_tolerance}});
  }
  j["max_violation"] = r.assessment.max_violation;
  j["metrics"] = Json::object();
  for (std::size_t m = 0; m < names.size(); ++m) j["metrics"][names[m]] = number(r.result.metrics[m]);
  j["status"] = status_name(r.result.status);
  j["message"] = r.result.message;
  add_samples(spec, problem, r, j);
  return j;
}

}  // namespace

std::optional<Record> overall_best(const OptimizationSpec& spec, const OptimizationTrace& trace) {
  std::optional<Record> best;
  for (std::size_t c = 0; c < spec.case_values.size(); ++c)
    if (auto r = best_record(trace, spec.settings, c); r && (!best || better_record(*r, *best, spec.settings))) best = r;
  return best;
}

std::optional<FreshCheck> fresh_check(const OptimizationSpec& spec, const OptimizationTrace& trace, int threads,
                                      const BatchRunner& batches) {
  const std::optional<Record> best = overall_best(spec, trace);
  if (!spec.fresh_samples || !best || !best->assessment.feasible) return std::nullopt;
  const Study& fresh = *spec.fresh_samples;
  const nlohmann::json candidate = candidate_document(spec, best->case_index, best->x);
  const Design design(fresh);
  std::vector<std::vector<nlohmann::json>> values;
  std::vector<nlohmann::json> docs;
  for (std::uint64_t i = 0; i < design.size(); ++i) {
    values.push_back(design.sample(i));
    docs.push_back(resolve_sample(fresh, values.back(), candidate));
  }
  SharedCache tables;
  const std::vector<Row> rows =
      (batches ? batches : BatchRunner(evaluate_batch))(*spec.evaluator, docs, tables, threads, fresh.design.seed, 0);
  FreshCheck c;
  c.csv = csv_header(fresh.columns());
  const auto outputs = spec.evaluator->outputs();
  std::uint64_t not_ok = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    append_row(c.csv, i, values[i], rows[i], outputs, fresh.output_indices);
    not_ok += rows[i].status == Status::ok ? 0 : 1;
  }
  c.summary = {{"design", Json::parse(fresh.resolved["design"].dump())}, {"samples", rows.size()}, {"not_ok", not_ok},
               {"rows", kFreshSamplesFile}};
  if (auto l = lock_in_json(spec, rows)) c.summary["lock_in"] = *l;
  return c;
}

Json best_json(const OptimizationSpec& spec, const StudyProblem& problem, const OptimizationTrace& trace,
               const FreshCheck* fresh) {
  Json j;
  j["name"] = spec.name;
  j["objective_column"] = problem.metric_names()[spec.settings.objective.metric];
  j["sense"] = spec.settings.objective.maximize ? "maximize" : "minimize";
  const std::optional<Record> best = overall_best(spec, trace);
  j["feasible"] = best && best->assessment.feasible;
  j["best"] = best ? design_json(spec, problem, *best) : Json(nullptr);
  if (fresh) {
    // Does the fresh set lock in no more often than the optimized set predicts?
    Json f = fresh->summary;
    if (f.contains("lock_in") && j["best"].contains("lock_in")) {
      const double upper = j["best"]["lock_in"]["wilson_95"][1].get<double>();
      f["lock_in_within_optimized_interval"] = f["lock_in"]["probability"].get<double>() <= upper;
    }
    j["fresh_samples"] = f;
  }
  if (!best) j["note"] = "every evaluation failed (see the messages in history.csv)";
  else if (!best->assessment.feasible) j["note"] = "no feasible design was found: \"best\" is the least infeasible one";
  if (spec.has_cases) {
    j["cases"] = Json::array();
    for (std::size_t c = 0; c < spec.case_values.size(); ++c) {
      const auto r = best_record(trace, spec.settings, c);
      j["cases"].push_back(r ? design_json(spec, problem, *r)
                             : Json{{"case", {{spec.case_column(), Json::parse(spec.case_values[c].dump())}}}, {"best", nullptr}});
    }
  }
  return j;
}

std::vector<std::pair<std::string, std::string>> best_design_files(const OptimizationSpec& spec,
                                                                   const OptimizationTrace& trace) {
  const std::optional<Record> best = overall_best(spec, trace);
  if (!best || !best->assessment.feasible) return {};
  nlohmann::json doc = candidate_document(spec, best->case_index, best->x);
  std::vector<std::pair<std::string, std::string>> files;
  bool vehicle_file = false;
  if (doc.contains("vehicle") && doc["vehicle"].is_object()) {
    try {
      (void)parse_vehicle(doc["vehicle"]);
      files.emplace_back("best-vehicle.json", doc["vehicle"].dump(2) + "\n");
      vehicle_file = true;
    } catch (const std::invalid_argument&) {
      // mass properties of a linear-aerodynamics scenario, not a vehicle description
    }
  }
  if (spec.kind == "trajectory") {
    if (vehicle_file) doc["vehicle"] = "best-vehicle.json";
    files.emplace_back("best-scenario.json", doc.dump(2) + "\n");
  }
  return files;
}

Json optimization_record(const OptimizationSpec& spec, const std::vector<std::string>& columns, const OptimizationTrace* trace) {
  const OptimizerSettings& s = spec.settings;
  Json r;
  r["spinfin_version"] = kVersion;
  r["optimization_hash"] = hash_text(spec.hash);
  r["complete"] = trace != nullptr;
  r["columns"] = columns;
  if (!spec.warnings.empty()) r["warnings"] = spec.warnings;  // legal but unusual values (docs/optimize.md)
  r["starts"] = Json::array();
  for (std::size_t c = 0; c < spec.case_values.size(); ++c)
    for (std::uint64_t k = 0; k < s.multistart.starts; ++k) {
      Json st;
      if (spec.has_cases) st["case"] = Json::parse(spec.case_values[c].dump());
      st["start"] = k;
      st["nlopt_seed"] = nlopt_seed(s, k);
      st["initial"] = variables_json(s, start_point(s, k));
      if (trace) {
        const StartSummary& sum = trace->starts[c * s.multistart.starts + k];
        st["result"] = sum.result;
        st["evaluations"] = sum.evaluations;
      }
      r["starts"].push_back(std::move(st));
    }
  if (spec.samples) {
    r["sample_seed"] = spec.sample_seed();
    // The frozen draws themselves, one object per sample (the same for every candidate).
    r["samples"] = Json::array();
    const Design design(*spec.samples);
    for (std::uint64_t i = 0; i < design.size(); ++i) {
      const auto values = design.sample(i);
      Json sample = Json::object();
      for (std::size_t p = 0; p < values.size(); ++p) sample[spec.samples->parameters[p].column] = Json::parse(values[p].dump());
      r["samples"].push_back(std::move(sample));
    }
  }
  r["optimization"] = Json::parse(spec.resolved.dump());
  return r;
}

}  // namespace spinfin::studies
