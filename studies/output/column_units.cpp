#include "studies/output/column_units.hpp"

#include <algorithm>
#include <string_view>
#include <utility>
#include <vector>

namespace spinfin::studies {

std::string unit_of_column(const std::string& name) {
  // Longest suffix first, so that speed_m_s reads m/s (not s) and clp_per_rad 1/rad (not rad).
  static const std::vector<std::pair<std::string_view, std::string_view>> kSuffixes = {
      {"_rad_s2", "rad/s²"}, {"_per_rad", "1/rad"}, {"_per_deg", "1/deg"}, {"_kg_m3", "kg/m³"}, {"_kg_m2", "kg·m²"},
      {"_over_d", "calibers"}, {"_per_m", "1/m"},  {"_m_s2", "m/s²"},      {"_deg_s", "deg/s"},   {"_rad_s", "rad/s"},
      {"_m_s", "m/s"},         {"_deg", "deg"},    {"_rad", "rad"},        {"_hz", "Hz"},         {"_kg", "kg"},
      {"_Pa", "Pa"},           {"_N", "N"},        {"_K", "K"},            {"_ms", "ms"},         {"_m", "m"},
      {"_s", "s"}};
  for (const auto& [suffix, unit] : kSuffixes)
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return std::string(unit);
  if (name == "status" || name == "message" || name.ends_with("_status")) return "";
  return "-";
}

nlohmann::ordered_json column_units(const Study& study) {
  std::vector<std::string> inputs, outcomes, statuses;
  for (const Parameter* p : study.sample_parameters()) inputs.push_back(p->column);
  if (study.evaluator)
    for (const OutputColumn& o : study.selected_outputs()) {
      if (o.boolean) outcomes.push_back(o.name);
      if (o.status) statuses.push_back(o.name);
    }
  const auto has = [](const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  };
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const std::string& c : study.columns()) {
    std::string role = "output";
    if (c == "sample" || c == "outer_sample" || c == "inner_sample") role = "index";
    else if (c == "status" || c == "message" || has(statuses, c)) role = "status";
    else if (has(inputs, c)) role = "input";
    else if (has(outcomes, c)) role = "outcome";
    const bool counted = role == "index";
    out.push_back({{"name", c}, {"role", role}, {"unit", counted ? "-" : (role == "outcome" ? "true/false" : unit_of_column(c))}});
  }
  return out;
}

}  // namespace spinfin::studies
