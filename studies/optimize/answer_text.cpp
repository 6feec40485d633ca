#include "studies/optimize/answer_text.hpp"

#include <cstdio>

namespace spinfin::studies {

namespace {

std::string g(double x, int digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

std::string with_unit(double x, const std::string& column) {
  const std::string u = unit_of(column);
  return g(x) + (u.empty() ? "" : " " + u);
}

std::string percent(double p) { return g(100 * p, 3) + " %"; }

}  // namespace

std::string unit_of(const std::string& c) {
  static const std::vector<std::pair<std::string, std::string>> kSuffixes = {
      {"_deg", "deg"}, {"_m2", "m^2"}, {"_N", "N"}, {"_Nm", "N m"}, {"_hz", "Hz"}, {"_Hz", "Hz"}, {"_s", "s"},
      {"_kg", "kg"},   {"_Pa", "Pa"},  {"_m_s", "m/s"}, {"_km", "km"}, {"_m", "m"}};
  for (const auto& [suffix, unit] : kSuffixes)
    if (c.size() > suffix.size() && c.compare(c.size() - suffix.size(), suffix.size(), suffix) == 0) return unit;
  return "";
}

namespace {

// "constraints: NAME = V >= B (met), ..." of the best design.
std::string constraint_line(const OptimizationSpec& spec, const Record& best) {
  const OptimizerSettings& s = spec.settings;
  std::string line = "constraints: ";
  for (std::size_t c = 0; c < s.constraints.size(); ++c) {
    const MetricBound& b = s.constraints[c];
    const Term& t = spec.terms[b.metric];
    const bool met = !best.assessment.failed && best.assessment.constraint_values[c] <= s.constraint_tolerance;
    if (c > 0) line += ", ";
    line += t.column + " = " + with_unit(best.result.metrics[b.metric], t.output) + (b.lower ? " >= " : " <= ") +
            with_unit(b.bound, t.output) + (met ? " (met)" : " (NOT met)");
  }
  return line;
}

// "fresh set (N draws the optimizer never saw): lock_in on K (P %, 95 % Wilson L-H %)".
std::string fresh_line(const nlohmann::ordered_json& fresh) {
  std::string line = "fresh set (" + std::to_string(fresh.value("samples", std::uint64_t{0})) + " draws the optimizer never saw): ";
  if (!fresh.contains("lock_in")) return line + "flown, no lock_in column (fresh-samples.csv)";
  const auto& l = fresh["lock_in"];
  const auto& w = l["wilson_95"];
  return line + "lock_in on " + std::to_string(l["samples"].get<std::uint64_t>()) + " (" + percent(l["probability"].get<double>()) +
         ", 95 % Wilson " + g(100 * w[0].get<double>(), 3) + "-" + percent(w[1].get<double>()) + ")";
}

}  // namespace

std::vector<std::string> answer_lines(const OptimizationSpec& spec, const std::optional<Record>& best,
                                      const nlohmann::ordered_json* certificate, const nlohmann::ordered_json* fresh) {
  std::vector<std::string> lines;
  if (!best) return {"no design: every evaluation failed (the messages are in history.csv)"};
  const OptimizerSettings& s = spec.settings;
  lines.push_back(std::string("best design (") + (best->assessment.feasible ? "feasible" : "NOT feasible: the least infeasible one") +
                  "): " + std::to_string(s.variables.size()) + " variable" + (s.variables.size() == 1 ? "" : "s"));
  for (std::size_t i = 0; i < s.variables.size(); ++i)
    lines.push_back("  " + s.variables[i].name + " = " + with_unit(best->x[i], s.variables[i].name) + " (" +
                    spec.candidates.parameters[i].path.text + ")");
  const Term& objective = spec.terms[s.objective.metric];
  lines.push_back("objective: " + objective.column + " = " + with_unit(best->assessment.objective, objective.output) + ", " +
                  (s.objective.maximize ? "maximized" : "minimized"));
  if (!spec.chance) {
    if (!spec.settings.constraints.empty()) lines.push_back(constraint_line(spec, *best));
    if (fresh != nullptr && !fresh->is_null()) lines.push_back(fresh_line(*fresh));
    return lines;
  }
  std::string fails;
  for (const Term& t : spec.terms) {
    if (!t.chance) continue;
    const ChanceTerm& c = *t.chance;
    const std::string name = spec.evaluator->outputs()[c.indicator].name;
    fails += fails.empty() ? "" : ", or ";
    fails += c.boolean ? name + " is true" : name + (c.upper ? " > " : " < ") + with_unit(c.threshold, name);
  }
  lines.push_back("a draw fails when: " + fails);
  if (certificate == nullptr || certificate->is_null()) {
    lines.push_back("certificate: none (no design met the chance constraints on the sample set)");
    return lines;
  }
  const auto& c = *certificate;
  const bool ok = c["certified"].get<bool>();
  lines.push_back("certificate: P(failure) <= " + percent(c["upper_bound"].get<double>()) + " at " +
                  percent(c["confidence"].get<double>()) + " confidence (" + std::to_string(c["failures"].get<std::uint64_t>()) +
                  " failures in " + std::to_string(c["fresh_samples"].get<std::uint64_t>()) +
                  " fresh draws, exact Clopper-Pearson bound); target " + percent(c["target"].get<double>()) + ": " +
                  (ok ? "certified" : "NOT certified"));
  return lines;
}

}  // namespace spinfin::studies
