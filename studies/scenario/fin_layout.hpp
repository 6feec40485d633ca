#pragma once
// Derived layout parameters: a study can vary the number of fins without listing each fin.
//
// `<owner>.fin_count` = N (integer >= 1): the owner's `fins` array becomes N copies of its first
// fin, at roll positions `roll_deg` = roll0 + 360 k / N (roll0 = the first fin's roll_deg, 0 if
// absent). `<owner>.fin_layout` = a named layout, the same with a fixed count and offset:
//   "two" (0, 180), "three" (0, 120, 240), "four" / "plus" (0, 90, 180, 270), "x" (45, 135, ...).
// Other fields of the first fin (cant, area, span, ...) are copied to every fin; a study can
// then still set `fins[*].cant_deg` or `fins[1].cant_deg` (applied after the layout).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace spinfin::studies {

inline constexpr const char* kFinCountKey = "fin_count";
inline constexpr const char* kFinLayoutKey = "fin_layout";
// The most fins one vehicle may carry, in a vehicle file or from a study's fin_count: the fin
// table's build grows with the fin count (1000 fins took over a minute), and no spin-finned
// vehicle has more than a handful.
inline constexpr int kMaxFins = 64;

struct FinLayout {
  int count = 0;
  double first_roll_deg = 0.0;  // used instead of the template's roll_deg when set
  bool fixed_offset = false;
};

// Named layouts, in documentation order.
std::vector<std::string> fin_layout_names();
std::optional<FinLayout> named_fin_layout(const std::string& name);

// Regenerates owner["fins"]; throws std::invalid_argument when owner has no non-empty `fins`.
void apply_fin_layout(nlohmann::json& owner, const FinLayout& layout);

// Checks a value for a fin_count (integer >= 1) / fin_layout (known name) parameter: "" or reason.
std::string check_fin_layout_value(const std::string& key, const nlohmann::json& value);

}  // namespace spinfin::studies
