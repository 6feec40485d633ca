#include "studies/scenario/fin_layout.hpp"

#include <stdexcept>

#include "studies/spec/spec_error.hpp"

namespace spinfin::studies {

std::vector<std::string> fin_layout_names() { return {"two", "three", "four", "plus", "x"}; }

std::optional<FinLayout> named_fin_layout(const std::string& name) {
  if (name == "two") return FinLayout{2, 0.0, true};
  if (name == "three") return FinLayout{3, 0.0, true};
  if (name == "four" || name == "plus") return FinLayout{4, 0.0, true};
  if (name == "x") return FinLayout{4, 45.0, true};
  return std::nullopt;
}

void apply_fin_layout(nlohmann::json& owner, const FinLayout& layout) {
  if (!owner.is_object() || !owner.contains("fins") || !owner["fins"].is_array() || owner["fins"].empty())
    throw std::invalid_argument("a fin layout needs a 'fins' array with at least one template fin");
  if (layout.count < 1) throw std::invalid_argument("fin count must be >= 1");
  const nlohmann::json fin_template = owner["fins"][0];
  double roll0 = layout.first_roll_deg;
  if (!layout.fixed_offset && fin_template.contains("roll_deg") && fin_template["roll_deg"].is_number())
    roll0 = fin_template["roll_deg"].get<double>();
  nlohmann::json fins = nlohmann::json::array();
  for (int k = 0; k < layout.count; ++k) {
    nlohmann::json fin = fin_template;
    fin["roll_deg"] = roll0 + 360.0 * k / layout.count;
    fins.push_back(std::move(fin));
  }
  owner["fins"] = std::move(fins);
}

std::string check_fin_layout_value(const std::string& key, const nlohmann::json& value) {
  if (key == kFinCountKey) {
    if (!value.is_number_integer() || value.get<long long>() < 1 || value.get<long long>() > kMaxFins)
      return "fin_count must be an integer in [1, " + std::to_string(kMaxFins) + "]";
    return "";
  }
  if (!value.is_string()) return "fin_layout must be a layout name";
  if (!named_fin_layout(value.get<std::string>()))
    return unknown_key_reason(value.get<std::string>(), fin_layout_names()).replace(0, 11, "unknown layout");
  return "";
}

}  // namespace spinfin::studies
