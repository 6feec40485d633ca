#include "tools/fuzz/json_mutator.hpp"

#include <array>
#include <limits>
#include <string_view>

namespace spinfin::fuzz {

using Json = nlohmann::ordered_json;

std::size_t pick(std::mt19937_64& rng, std::size_t n) { return static_cast<std::size_t>(rng() % n); }

namespace {

// Every value's JSON pointer, the root included.
void collect_pointers(const Json& j, const Json::json_pointer& at, std::vector<Json::json_pointer>& out) {
  out.push_back(at);
  if (j.is_object())
    for (const auto& item : j.items()) collect_pointers(item.value(), at / item.key(), out);
  else if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) collect_pointers(j[i], at / i, out);
}

// Numbers at the edges of what doubles and the integer types hold, and ones just past a bound.
Json extreme_number(std::mt19937_64& rng) {
  static const std::array<double, 14> doubles{0.0, -0.0, -1.0, 1e308, -1e308, 5e-324, 1e-320, 1e-9,
                                              0.5, 1e16, 360.0000001, 89.99999999, 1.00000001, -1e-12};
  switch (pick(rng, 4)) {
    case 0: return std::numeric_limits<std::uint64_t>::max();
    case 1: return std::numeric_limits<std::int64_t>::min();
    case 2: return std::uint64_t{4294967295};
    default: return doubles[pick(rng, doubles.size())];
  }
}

// A plausible neighbour of a number (most survive the readers, so the code past them is reached):
// a relative nudge, a factor of ten, the sign flipped, a turn added, zero.
Json perturbed(const Json& v, std::mt19937_64& rng) {
  const double x = v.get<double>();
  switch (pick(rng, 6)) {
    case 0: return x * (1.0 + 1e-12);
    case 1: return x * 10.0;
    case 2: return x / 10.0;
    case 3: return -x;
    case 4: return x + 360.0;
    default: return 0.0;
  }
}

Json other_type(std::mt19937_64& rng) {
  switch (pick(rng, 7)) {
    case 0: return "x";
    case 1: return true;
    case 2: return nullptr;
    case 3: return Json::array();
    case 4: return Json::object();
    case 5: return Json::array({1, 2, 3});
    default: return Json{{"min", 0}, {"max", 1}, {"count", 1000000000}};
  }
}

Json file_reference(std::mt19937_64& rng) {
  static const std::array<const char*, 10> targets{"/dev/zero", "/dev/null", "/proc/self/status", ".",
                                                   "missing.json", "../", "/etc/passwd", "fuzz-input.json",
                                                   "link-loop.json", "link-to-zero.json"};  // links: campaign.cpp
  return Json{{"$file", targets[pick(rng, targets.size())]}};
}

// Deep nesting is spliced into the text after dump (expand_nesting): nlohmann's dump recurses,
// and 50,000 levels would overflow the driver's own stack.
constexpr std::string_view kNestMarker = "@@fuzz-nest:";

Json nested(std::mt19937_64& rng) {
  static const std::array<int, 6> depths{10, 63, 64, 65, 300, 50000};
  return std::string(kNestMarker) + std::to_string(depths[pick(rng, depths.size())]) + (pick(rng, 2) ? "[" : "{");
}

std::string expand_nesting(std::string text) {
  for (std::size_t at; (at = text.find(kNestMarker)) != std::string::npos;) {
    const std::size_t begin = at - 1, end = text.find('"', at) + 1;  // the quoted marker
    const std::string marker = text.substr(at + kNestMarker.size(), end - 1 - at - kNestMarker.size());
    const int depth = std::stoi(marker);
    const bool arrays = marker.back() == '[';
    std::string deep;
    for (int i = 0; i < depth; ++i) deep += arrays ? "[" : "{\"a\":";
    deep += "1";
    deep.append(static_cast<std::size_t>(depth), arrays ? ']' : '}');
    text.replace(begin, end - begin, deep);
  }
  return text;
}

std::string long_string(std::mt19937_64& rng) {
  static const std::array<std::size_t, 3> sizes{1000, (std::size_t{64} << 10) + 1, std::size_t{1} << 20};
  return std::string(sizes[pick(rng, sizes.size())], "ab,\"\n"[pick(rng, 5)]);
}

enum class Edit { extreme, nudge, other_type, file_reference, nested, long_string, array_blowup, remove, misspell };

// The weights (out of 20) favour numbers, where the physics starts, over the structural damage
// the limits refuse up front.
constexpr std::array<Edit, 20> kEdits{
    Edit::extreme,     Edit::extreme,      Edit::extreme,        Edit::extreme,  Edit::extreme,
    Edit::nudge,       Edit::nudge,        Edit::nudge,          Edit::nudge,    Edit::nudge,
    Edit::other_type,  Edit::other_type,   Edit::remove,         Edit::remove,   Edit::misspell,
    Edit::file_reference, Edit::nested,    Edit::long_string,    Edit::array_blowup, Edit::nudge};

// One edit of the value at `p` in `doc`; returns its description.
std::string edit_value(Json& doc, const Json::json_pointer& p, std::mt19937_64& rng) {
  Json& v = doc[p];
  const std::string where = p.to_string().empty() ? "/" : p.to_string();
  Edit edit = kEdits[pick(rng, kEdits.size())];
  if (edit == Edit::nudge && !v.is_number()) edit = Edit::extreme;
  if (edit == Edit::array_blowup && !(v.is_array() && !v.empty())) edit = Edit::extreme;
  if ((edit == Edit::remove || edit == Edit::misspell) && p.empty()) edit = Edit::other_type;
  if (edit == Edit::misspell && !doc[p.parent_pointer()].is_object()) edit = Edit::remove;
  switch (edit) {
    case Edit::extreme: v = extreme_number(rng); return where + ": number " + v.dump();
    case Edit::nudge: v = perturbed(v, rng); return where + ": nudged to " + v.dump();
    case Edit::other_type: v = other_type(rng); return where + ": " + v.dump();
    case Edit::file_reference: v = file_reference(rng); return where + ": " + v.dump();
    case Edit::nested: v = nested(rng); return where + ": nested";
    case Edit::long_string:
      v = long_string(rng);
      return where + ": string of " + std::to_string(v.get_ref<const std::string&>().size());
    case Edit::array_blowup: {
      const Json first = v[0];
      const std::size_t copies = pick(rng, 2) ? 100 : 10000;
      for (std::size_t i = 0; i < copies; ++i) v.push_back(first);
      return where + ": array x" + std::to_string(copies);
    }
    case Edit::remove: {  // a member, or an element
      Json& parent = doc[p.parent_pointer()];
      if (parent.is_object()) parent.erase(p.back());
      else parent.erase(parent.begin() + static_cast<std::ptrdiff_t>(std::stoul(p.back())));
      return where + ": removed";
    }
    case Edit::misspell: {
      Json& parent = doc[p.parent_pointer()];
      std::string key = p.back();
      const Json value = parent[key];
      parent.erase(key);
      if (key.size() > 1) std::swap(key[0], key[1]);
      parent[key + "_"] = value;
      return where + ": key misspelt";
    }
  }
  return where + ": kept";
}

// Text-level damage: a file cut short (a crash while it was written), a garbled byte, a number
// too large for a double, a NUL.
std::string edit_text(std::string text, std::mt19937_64& rng, std::vector<std::string>& edits) {
  if (text.empty()) return text;
  const std::size_t at = pick(rng, text.size());
  switch (pick(rng, 4)) {
    case 0: edits.push_back("text cut at " + std::to_string(at)); return text.substr(0, at);
    case 1: text[at] = static_cast<char>(rng() & 0xff); edits.push_back("byte " + std::to_string(at)); return text;
    case 2: {
      const std::size_t digit = text.find_first_of("0123456789", at);
      if (digit == std::string::npos) break;
      edits.push_back("1e999 at " + std::to_string(digit));
      return text.replace(digit, 1, "1e999");
    }
    default: break;
  }
  text.insert(at, 1, '\0');
  edits.push_back("NUL at " + std::to_string(at));
  return text;
}

}  // namespace

Mutant mutate_json(const Json& seed, std::mt19937_64& rng) {
  Mutant m;
  Json doc = seed;
  const std::size_t edits = pick(rng, 2) ? 1 : 2 + pick(rng, 2);  // half single edits, half 2-3 stacked
  for (std::size_t e = 0; e < edits; ++e) {
    std::vector<Json::json_pointer> pointers, leaves;
    collect_pointers(doc, Json::json_pointer{}, pointers);
    for (const auto& p : pointers)
      if (!doc[p].is_structured()) leaves.push_back(p);
    // Leaves are where typed values live: prefer them 3:1 over containers.
    const auto& from = !leaves.empty() && pick(rng, 4) != 0 ? leaves : pointers;
    m.edits.push_back(edit_value(doc, from[pick(rng, from.size())], rng));
  }
  m.text = expand_nesting(doc.dump(2));
  if (pick(rng, 8) == 0) m.text = edit_text(std::move(m.text), rng, m.edits);
  return m;
}

}  // namespace spinfin::fuzz
