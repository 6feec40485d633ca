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
    }
  }
  return warnings;
}

}  // namespace spinfin::studies
