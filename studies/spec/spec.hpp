#pragma once
// A study file parsed and validated into plain typed structs (format: docs/studies.md).
//
// Everything that can be checked without evaluating is checked here, and every error names the
// JSON pointer, the value and the reason (SpecError), so a bad study fails before any output
// folder is touched and before any evaluation runs.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/aggregate/aggregate.hpp"
#include "studies/kinds/evaluator.hpp"
#include "studies/spec/parameter_path.hpp"
#include "studies/spec/spec_error.hpp"

namespace spinfin::studies {

enum class DesignType { grid, zip, one_at_a_time, latin_hypercube, monte_carlo, sobol };
enum class DistributionType { uniform, normal, truncated_normal, choice };
enum class ParameterRole { plain, fin_count, fin_layout };

std::vector<std::string> design_type_names();
std::string design_type_name(DesignType t);
bool is_random(DesignType t);
std::vector<std::string> distribution_type_names();  // in DistributionType order
std::string distribution_type_name(DistributionType t);

struct Distribution {
  DistributionType type = DistributionType::uniform;
  double mean = 0.0, std = 1.0;  // normal, truncated_normal
  double min = 0.0, max = 1.0;   // uniform, truncated_normal
  std::vector<nlohmann::json> choices;  // choice: the values (numbers, strings, fin counts, layouts)
  std::vector<double> cumulative;       // choice: cumulative probabilities, the last exactly 1
  // Value at cumulative probability u in (0, 1) (inverse CDF), used by both LHS and Monte Carlo.
  double quantile(double u) const;
  // The sample value at u: quantile(u) as a JSON number, or for a choice the value whose
  // cumulative interval holds u (so LHS strata spread over the choices in their proportions).
  nlohmann::json draw(double u) const;
  // The value in standard-normal space, z = Phi^-1(F(value)) (the Rosenblatt transform of one
  // independent input; a normal's z is (x - mean) / std itself): how unlikely a draw is, for the
  // most likely failure draw of reliability analysis (Hasofer & Lind 1974). A choice takes the
  // middle of its value's probability interval; a value outside the distribution is NaN.
  double standard_normal(const nlohmann::json& value) const;
};

struct Parameter {
  ParameterPath path;
  ParameterRole role = ParameterRole::plain;
  std::string column;                       // CSV column name
  std::vector<nlohmann::json> values;       // list designs
  nlohmann::json nominal;                   // one_at_a_time centre
  std::optional<Distribution> distribution; // random designs
};

struct DesignSpec {
  DesignType type = DesignType::grid;
  std::uint64_t samples = 0;  // random designs (sobol: base points, N (d + 2) rows)
  std::uint64_t seed = 1;
};

// A nested design's inner sample set (docs/studies.md "Nested designs"): every outer point is
// evaluated at each inner sample, and the inner samples are the same draws for every outer point
// (common random numbers: they depend on the inner seed and the inner index only). `summary` is
// how summary.csv aggregates the inner rows of one outer point.
struct InnerDesign {
  DesignSpec design;
  std::vector<Parameter> parameters;
  AggregateOptions summary;
};

struct Study {
  std::string name;
  std::string kind;
  nlohmann::json base;  // with files and "$file" references resolved inline
  std::vector<Parameter> parameters;
  DesignSpec design;                 // the (outer) design of `parameters`
  std::optional<InnerDesign> inner;  // nested designs only
  std::vector<std::string> outputs;          // selected output columns, in evaluator order
  std::vector<std::size_t> output_indices;   // into evaluator->outputs()
  std::shared_ptr<const Evaluator> evaluator;  // null only when parsed without requiring the kind
  // One line each for what was accepted but is said differently now (an output's old name).
  std::vector<std::string> notices;
  // Legal but unusual values of the base or of a parameter (Evaluator::unusual_inputs), each
  // once: said on stderr by `spinfin study` and kept in study.json's "warnings".
  std::vector<std::string> warnings;
  nlohmann::json resolved;  // the canonical resolved study (written to study.json, hashed)
  std::uint64_t hash = 0;   // json_hash(resolved)

  // CSV header columns: sample, (nested: outer_sample, inner_sample,) parameters, inner
  // parameters, outputs, status, message.
  std::vector<std::string> columns() const;
  // Every parameter a sample gives a value to, in the order of Design::sample's values: the
  // (outer) parameters, then the inner ones.
  std::vector<const Parameter*> sample_parameters() const;
  // The selected output columns (evaluator->outputs() at output_indices); needs the evaluator.
  std::vector<OutputColumn> selected_outputs() const;
  // The JSON pointer of sample_parameters()[k]: /parameters/k, or /design/inner/parameters/j.
  std::string parameter_pointer(std::size_t k) const;
};

struct ParseOptions {
  std::filesystem::path base_dir = ".";  // where relative file references are resolved
  // When false, a known but unavailable kind (e.g. `fins` before its evaluator lands) is accepted
  // and only the kind-independent rules are checked (used to test the ready-made studies).
  bool require_available_kind = true;
};

Study parse_study(const nlohmann::json& doc, const ParseOptions& options = {});

// The `base` of a study-like file (also an optimization file): an object, or a JSON file named
// relative to `base_dir`; every {"$file": ...} inside inlined; then the kind's prepare_base
// (`evaluator` may be null). Errors are SpecErrors under /base.
nlohmann::json read_base(const nlohmann::json& base, const std::filesystem::path& base_dir, const Evaluator* evaluator);

// Reads and parses a study file (malformed JSON is a SpecError naming the line and column);
// relative references are resolved from the file's folder.
Study load_study(const std::filesystem::path& file, bool require_available_kind = true);

// The sample document: the base with this sample's parameter values applied (fin layouts first,
// then paths in parameter order). Throws std::invalid_argument when a path does not exist in
// this sample (e.g. fins[3] of a two-fin layout).
nlohmann::json resolve_sample(const Study& study, const std::vector<nlohmann::json>& values);
// The same values applied to another document than the study's base (an optimizer's candidate).
nlohmann::json resolve_sample(const Study& study, const std::vector<nlohmann::json>& values,
                              const nlohmann::json& base);
// Applies values[i] of params[i] to `doc`: fin layouts first, then paths in order.
void apply_parameters(nlohmann::json& doc, const std::vector<const Parameter*>& params,
                      const std::vector<nlohmann::json>& values);
// Applies one parameter's value to `doc` (a fin layout rebuilds the fins beside it). Throws
// std::invalid_argument when the path does not exist in `doc`.
void apply_parameter(nlohmann::json& doc, const Parameter& p, const nlohmann::json& value);

}  // namespace spinfin::studies
