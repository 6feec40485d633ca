// What every kind shares: input domains (NumberRange), their check on a study's base, and the
// typed reading of a numeric input from a sample document.
#include "studies/kinds/evaluator.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "studies/spec/spec_error.hpp"

namespace spinfin::studies {

std::string NumberRange::violation(double x) const {
  const bool below = open_min ? !(x > min) : !(x >= min);
  const bool above = open_max ? !(x < max) : !(x <= max);
  if (!below && !above) return "";
  const auto text = [](double b) {  // the shortest text that reads back to b: 1.00000001, not 1
    if (std::isinf(b)) return std::string(b > 0 ? "inf" : "-inf");
    char buf[32];
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, b).ptr);
  };
  std::ostringstream o;
  o << "value " << text(x) << " is outside " << (open_min ? "(" : "[") << text(min) << ", " << text(max)
    << (open_max ? ")" : "]");
  if (!why.empty()) o << ": " << why;
  return o.str();
}

void Evaluator::check_input_ranges(const nlohmann::json& base) const {
  for (const InputSpec& in : inputs()) {
    if (!in.range || !base.contains(in.key) || !base[in.key].is_number()) continue;
    if (auto why = in.range->violation(base[in.key].get<double>()); !why.empty())
      throw SpecError("/base/" + in.key, why, &base[in.key]);
  }
}

double number_input(const nlohmann::json& sample, const std::string& key, std::optional<double> fallback) {
  const auto it = sample.find(key);
  if (it == sample.end() || it->is_null()) {
    if (fallback) return *fallback;
    throw std::invalid_argument("input '" + key + "' is missing");
  }
  if (!it->is_number()) throw std::invalid_argument("input '" + key + "' must be a number");
  return it->get<double>();
}

}  // namespace spinfin::studies

namespace spinfin::studies {

std::optional<Status> status_of_value(double v) {
  for (const Status s : all_statuses)
    if (status_value(s) == v) return s;
  return std::nullopt;
}

}  // namespace spinfin::studies
