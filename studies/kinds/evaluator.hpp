#pragma once
// What a study evaluates: one pure function of one resolved sample document.
//
// An Evaluator declares its kind name, the top-level inputs it reads from the sample document
// (so the study validator can reject typos and missing inputs before anything runs) and its
// output columns (names carry units). evaluate() must be thread-safe (it is const and called
// concurrently); expensive shared inputs go through ctx.cache. It reports physics outside its
// range through Row::status and may throw: the runner turns an exception into status `error`
// with the message, and a point never stops the study.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/core/status.hpp"
#include "studies/run/shared_cache.hpp"

namespace spinfin::studies {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The allowed domain of a numeric input (not where the physics succeeds: a detached shock is a
// row status, a Mach number below 1 is a bad study).
struct NumberRange {
  double min = -kInfinity, max = kInfinity;
  bool open_min = false, open_max = false;
  std::string why;  // e.g. "supersonic free stream"
  // "" when x is inside, else e.g. "value 0.5 is outside (1, inf): supersonic free stream".
  std::string violation(double x) const;
};

struct InputSpec {
  std::string key;          // top-level key of the sample document, with unit (e.g. half_angle_deg)
  std::string description;
  bool required = true;     // else `default_value` is used when absent
  nlohmann::json default_value;
  bool numeric = true;      // the value must be a JSON number
  std::optional<NumberRange> range;  // numeric inputs: the allowed values
};

struct OutputColumn {
  std::string name;         // CSV column, with unit (e.g. shock_angle_deg, surface_pressure_ratio)
  std::string description;
  // A yes/no outcome (lock_in, alpha_divergence, ...): the evaluator's value is 1 or 0, the CSV
  // cell `true` or `false` (as in summary.json).
  bool boolean = false;
  // May be empty with status ok: no value applies to this sample (entropy_swallowed_fraction of
  // a flight on linear aerodynamics). Other outputs must have a value when the status is ok.
  bool optional = false;
  // A validity status in the vocabulary of the row's `status` (lock_in_status: the validity of
  // the flight when its lock-in was decided): the evaluator's value is status_value(s), the CSV
  // cell the status name. The status of outcome X, when a kind has one, is the column X_status
  // (studies/aggregate/outcome_trust.hpp).
  bool status = false;
  // A number (neither a yes/no outcome nor a status): what statistics and optimizers may use.
  bool numeric() const { return !boolean && !status; }
};

// A status output's value (OutputColumn::status) and back: the enumerator as a number, none for a
// value that is no status.
inline double status_value(Status s) { return static_cast<double>(static_cast<int>(s)); }
std::optional<Status> status_of_value(double v);

struct Row {
  std::vector<double> values;  // one per Evaluator::outputs(), NaN = no value (written empty);
                               // boolean outputs 1 (true) or 0 (false)
  Status status = Status::ok;
  std::string message;          // why, for a non-ok status
};

struct SampleContext {
  std::uint64_t index = 0;        // sample index in the study
  std::uint64_t stream_seed = 0;  // seed of this sample's own random stream (see random.hpp)
  SharedCache& cache;
};

// The largest |value| a numeric parameter can give its path: a list's largest |number|, a
// bounded distribution's largest |bound|, a normal's |mean| + 6 std.
struct ParameterReach {
  std::string path;
  double max_abs = 0.0;
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  virtual std::string kind() const = 0;
  virtual std::vector<InputSpec> inputs() const = 0;
  // When false, the validator checks only that parameter paths exist in the base document
  // (kinds whose inputs are nested documents such as `vehicle`).
  virtual bool strict_inputs() const { return true; }
  // Completes the base document before parameters are checked, e.g. inlines a file it names so
  // that the file's fields become addressable parameter paths; `dir` is where relative names
  // are resolved (the base file's folder). Throws SpecError under /base. Default: nothing.
  virtual void prepare_base(nlohmann::json& /*base*/, const std::filesystem::path& /*dir*/) const {}
  // Completes the base once the parameters are known (after prepare_base, before values are
  // checked): `reach` gives, per numeric parameter path, the largest |value| it can take, e.g.
  // to size a shared table for every sample at once. Default: nothing.
  virtual void prepare_for_parameters(nlohmann::json& /*base*/, const std::vector<ParameterReach>& /*reach*/) const {}
  // Checks the resolved base document before anything runs (e.g. that `vehicle` is a complete
  // vehicle); throws SpecError with a pointer under /base. It is also called with each
  // parameter value applied alone (spec_values.hpp). The default checks the declared ranges of
  // the inputs present (check_input_ranges).
  virtual void validate_base(const nlohmann::json& base) const { check_input_ranges(base); }
  // Legal values of a base document far outside the cases the models were checked on, as warnings
  // ("POINTER: value V is above U: why (source)", pointers inside the document), never errors;
  // called like validate_base. Default: none.
  virtual std::vector<std::string> unusual_inputs(const nlohmann::json& /*base*/) const { return {}; }
  // The sample document reduced to what the evaluation reads: keys that the kind provably ignores
  // here are removed (a flight's description; its control gains with the control off). Two
  // values of a parameter with the same resolved inputs make the same rows, so the study is
  // refused (spec_values.hpp). It must never remove an input that can change a row. Default:
  // the document (a strict kind reads every key it accepts).
  virtual nlohmann::json resolved_inputs(const nlohmann::json& sample) const { return sample; }
  // Throws SpecError at /base/KEY for a present numeric input outside its declared range.
  void check_input_ranges(const nlohmann::json& base) const;
  // Output columns: numbers, or yes/no outcomes (OutputColumn::boolean: 1 / 0 here, true / false
  // in the CSV).
  virtual std::vector<OutputColumn> outputs() const = 0;
  virtual Row evaluate(const nlohmann::json& sample, SampleContext& ctx) const = 0;
};

// Reads input `key` of `sample` as a number (its declared default when absent). Throws
// std::invalid_argument naming the key when it is present but not a number.
double number_input(const nlohmann::json& sample, const std::string& key, std::optional<double> fallback = std::nullopt);

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// ---- the registry of evaluation kinds ----------------------------------------------------------

using EvaluatorFactory = std::function<std::unique_ptr<Evaluator>()>;

struct KindInfo {
  std::string name;
  std::string description;
  EvaluatorFactory factory;  // empty: the kind is known but not available in this build
  bool test_only = false;    // listed only when SPINFIN_TEST_EVALUATORS=1 is set
};

// Every known kind (crossflow, fins, trajectory, cone, shock, ...). Test-only kinds are
// included only when the environment variable SPINFIN_TEST_EVALUATORS is "1".
std::vector<KindInfo> evaluation_kinds();

// Names for "closest valid" suggestions.
std::vector<std::string> evaluation_kind_names();

// The kind, or nullopt when unknown.
std::optional<KindInfo> find_kind(const std::string& name);

}  // namespace spinfin::studies
