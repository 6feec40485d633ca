#pragma once
// An optimization file (format: docs/optimize.md) parsed and validated into plain structs.
//
// It borrows the study machinery: the base document is read like a study's (files, "$file",
// the kind's prepare_base); the design variables and the enumerated cases become the
// parameters of a study of the same kind on that base (so their paths, types and every bound
// are checked by the kind before anything runs, and a candidate is resolve_sample of its
// values), and the frozen asymmetry sample set is a study of its own (any design, its own
// seed), resolved on each candidate. Every error names the optimization file's JSON pointer
// (SpecError, exit 2).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/optimize/chance_settings.hpp"
#include "studies/optimize/settings.hpp"
#include "studies/optimize/worst_case_settings.hpp"
#include "studies/spec/spec.hpp"

namespace spinfin::studies {

enum class Aggregate { min, max, mean, quantile };

// Outputs computed from the candidate document itself, not evaluated per sample.
enum class DesignOutput { none, fin_area_m2, fin_area_fraction };

// One aggregated output: a metric column of the history.
struct Term {
  std::string output;                        // an output of the kind, or a design output
  std::size_t output_index = 0;              // into evaluator->outputs() (kind outputs)
  DesignOutput design = DesignOutput::none;  // a design output instead
  Aggregate aggregate = Aggregate::max;      // "worst" is resolved by the sense it is used in
  double quantile = 0.5;                     // Aggregate::quantile
  bool low_is_bad = false;                   // the bad end of the output (where it is first used)
  std::string column;                        // e.g. max_peak_alpha_deg, q90_peak_alpha_deg, fin_area_m2
  std::optional<ChanceTerm> chance;          // a chance constraint's smoothed quantile (column chance_<output>)
  bool worst_case = false;                   // over the tolerance box ("over": "worst_case"; column worst_case_<output>)
};

struct OptimizationSpec {
  std::string name, description, kind;
  std::shared_ptr<const Evaluator> evaluator;
  nlohmann::json base;  // resolved (files inlined)
  // Parameters: the variables in order, then the cases' parameter when there are cases.
  Study candidates;
  bool has_cases = false;
  std::vector<nlohmann::json> case_values;  // one optimization per value ({null} without cases)
  std::optional<Study> samples;             // the frozen sample set; none: the candidate alone
  std::optional<Study> fresh_samples;       // the same parameters, another design: the best design's check
  std::vector<Term> terms;                  // the metrics, in Problem::metric_names() order
  std::optional<ChanceSettings> chance;     // with chance constraints: the stages and the certificate
  std::optional<WorstCaseSettings> worst_case;  // with worst-case constraints: the inner search
  OptimizerSettings settings;               // objective / constraints index `terms`
  // Legal but unusual values (Evaluator::unusual_inputs) named by their pointers in the file: said
  // on stderr by `spinfin optimize` and kept in optimization.json's "warnings".
  std::vector<std::string> warnings;
  nlohmann::json resolved;                  // canonical resolved form (optimization.json, hash)
  nlohmann::json source;                    // the file as read, and the folder its names are relative to
  std::filesystem::path source_dir;         // (a target sweep parses one variant per target)
  std::uint64_t hash = 0;

  std::uint64_t sample_seed() const { return samples ? samples->design.seed : 0; }
  std::uint64_t sample_count() const;  // 1 without a sample set
  std::string case_column() const;     // the cases' column name ("" without cases)
};

OptimizationSpec parse_optimization(const nlohmann::json& doc, const std::filesystem::path& base_dir = ".");
OptimizationSpec load_optimization(const std::filesystem::path& file);

// The candidate document of case `case_index` at x (the variables' units).
nlohmann::json candidate_document(const OptimizationSpec& spec, std::size_t case_index, const std::vector<double>& x);

}  // namespace spinfin::studies
