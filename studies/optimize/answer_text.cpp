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

std::vector<std::string> answer_lines(const OptimizationSpec& spec, const std::optional<Record>& best,
                                      const nlohmann::ordered_json* certificate) {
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
  if (!spec.chance) return lines;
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
