#include "studies/spec/spec_values.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "studies/spec/spec_error.hpp"
#include "studies/spec/spec_reader.hpp"

namespace spinfin::studies {

namespace {

using Candidate = std::pair<std::string, nlohmann::json>;  // JSON pointer of the value, value

// Long lists (ranges of thousands of points) are checked at their ends and extremes: validity
// of a numeric field is an interval, and each check parses the whole base document.
constexpr std::size_t kCheckAll = 64;

std::vector<Candidate> list_candidates(const Parameter& p, const nlohmann::json& entry, const std::string& ptr) {
  std::vector<Candidate> c;
  const bool listed = entry.contains("values");
  const std::string where = pointer_join(ptr, listed ? "values" : "range");
  const auto add = [&](std::size_t k) { c.emplace_back(listed ? pointer_join(where, k) : where, p.values[k]); };
  if (p.values.size() <= kCheckAll) {
    for (std::size_t k = 0; k < p.values.size(); ++k) add(k);
  } else {
    add(0);
    add(p.values.size() - 1);
    if (p.values.front().is_number()) {
      const auto by_value = [](const nlohmann::json& a, const nlohmann::json& b) { return a.get<double>() < b.get<double>(); };
      add(static_cast<std::size_t>(std::min_element(p.values.begin(), p.values.end(), by_value) - p.values.begin()));
      add(static_cast<std::size_t>(std::max_element(p.values.begin(), p.values.end(), by_value) - p.values.begin()));
    }
  }
  if (!p.nominal.is_null()) c.emplace_back(pointer_join(ptr, "nominal"), p.nominal);
  return c;
}

std::vector<Candidate> distribution_candidates(const Distribution& d, const std::string& ptr) {
  const std::string where = pointer_join(ptr, "distribution");
  std::vector<Candidate> c;
  switch (d.type) {
    case DistributionType::choice:
      for (std::size_t k = 0; k < d.choices.size(); ++k) c.emplace_back(pointer_join(pointer_join(where, "values"), k), d.choices[k]);
      break;
    case DistributionType::normal:  // unbounded: the centre; the tails are the rows' business
      c.emplace_back(pointer_join(where, "mean"), d.mean);
      break;
    case DistributionType::uniform:
    case DistributionType::truncated_normal:
      c.emplace_back(pointer_join(where, "min"), d.min);
      c.emplace_back(pointer_join(where, "max"), d.max);
      break;
  }
  return c;
}

// Whether another parameter sets a key in the same top-level block (control.enabled next to
// control.gain_s): then what one value alone resolves to says nothing about the rows.
bool shares_block(const std::vector<const Parameter*>& params, std::size_t i) {
  for (std::size_t j = 0; j < params.size(); ++j)
    if (j != i && params[j]->path.steps[0].key == params[i]->path.steps[0].key) return true;
  return false;
}

// Refuses parameter i when its distinct values, each applied alone, give the kind the same
// resolved inputs (Evaluator::resolved_inputs): every row would repeat the others.
void check_changes_inputs(const Study& study, const std::vector<const Parameter*>& params, std::size_t i,
                          const std::vector<std::pair<nlohmann::json, nlohmann::json>>& resolved) {
  if (resolved.size() < 2 || shares_block(params, i)) return;
  for (std::size_t k = 1; k < resolved.size(); ++k)
    if (resolved[k].second != resolved[0].second) return;
  const nlohmann::json& a = resolved[0].first;
  const nlohmann::json& b = resolved[1].first;
  throw SpecError(study.parameter_pointer(i),
                  params[i]->path.text + " changes no input of the evaluation: its values " + short_dump(a) + " and " +
                      short_dump(b) + " give kind '" + study.kind +
                      "' the same inputs, so every row would repeat (e.g. a control setting with \"control\": "
                      "{\"enabled\": false}, or a description); remove it or make it count");
}

}  // namespace

std::vector<std::string> check_parameter_values(const Study& study, const nlohmann::json& doc) {
  std::vector<std::string> warnings;
  if (!study.evaluator) return warnings;
  const std::vector<std::string> of_base = study.evaluator->unusual_inputs(study.base);
  const std::vector<const Parameter*> params = study.sample_parameters();
  for (std::size_t i = 0; i < params.size(); ++i) {
    const Parameter& p = *params[i];
    const bool outer = i < study.parameters.size();  // else the inner set's (nested designs)
    const std::string ptr = study.parameter_pointer(i);
    const std::size_t k = outer ? i : i - study.parameters.size();
    const nlohmann::json& entry = outer ? doc["parameters"][k] : doc["design"]["inner"]["parameters"][k];
    const std::vector<Candidate> candidates =
        p.distribution ? distribution_candidates(*p.distribution, ptr) : list_candidates(p, entry, ptr);
    std::vector<std::pair<nlohmann::json, nlohmann::json>> resolved;  // distinct value, its resolved inputs
    for (const auto& [where, value] : candidates) {
      nlohmann::json trial = study.base;
      try {
        apply_parameter(trial, p, value);
      } catch (const std::invalid_argument&) {
        continue;  // the path needs another parameter's value (e.g. a fin count) first
      }
      try {
        study.evaluator->validate_base(trial);
      } catch (const SpecError& e) {
        throw SpecError(where, "with " + p.path.text + " = " + short_dump(value) + ": " + e.pointer() + ": " + e.reason());
      } catch (const std::invalid_argument& e) {
        throw SpecError(where, "with " + p.path.text + " = " + short_dump(value) + ": " + e.what());
      }
      for (const std::string& w : study.evaluator->unusual_inputs(trial))  // those of this value, not the base's
        if (std::find(of_base.begin(), of_base.end(), w) == of_base.end())
          warnings.push_back(where + ": with " + p.path.text + " = " + short_dump(value) + ": /base" + w);
      const bool seen = std::any_of(resolved.begin(), resolved.end(), [&](const auto& r) { return r.first == value; });
      if (!seen) resolved.emplace_back(value, study.evaluator->resolved_inputs(trial));
    }
    check_changes_inputs(study, params, i, resolved);
  }
  return warnings;
}

}  // namespace spinfin::studies
