#include "studies/spec/parameter_path.hpp"

#include <cctype>
#include <stdexcept>

#include "studies/spec/spec_error.hpp"

namespace spinfin::studies {

ParameterPath ParameterPath::parse(const std::string& text) {
  ParameterPath p;
  p.text = text;
  std::size_t i = 0;
  const auto bad = [&](const std::string& why) {
    throw std::invalid_argument("bad parameter path '" + visible(text) + "': " + why);
  };
  if (text.empty()) bad("empty path");
  bool expect_key = true;
  while (i < text.size()) {
    if (text[i] == '[') {
      const std::size_t close = text.find(']', i);
      if (close == std::string::npos) bad("missing ']'");
      const std::string inside = text.substr(i + 1, close - i - 1);
      PathStep s;
      s.is_index = true;
      if (inside == "*") {
        s.index = PathStep::kAll;
      } else {
        if (inside.empty() || inside.size() > 9) bad("array index must be a number or *");
        for (const char c : inside)
          if (!std::isdigit(static_cast<unsigned char>(c))) bad("array index must be a number or *");
        s.index = std::stoul(inside);
      }
      if (p.steps.empty()) bad("a path starts with a key");
      p.steps.push_back(s);
      i = close + 1;
      expect_key = false;
      continue;
    }
    if (text[i] == '.') {
      if (expect_key) bad("empty key");
      ++i;
      expect_key = true;
      continue;
    }
    if (!expect_key) bad("expected '.' or '[' after ']'");
    std::size_t end = i;
    while (end < text.size() && text[end] != '.' && text[end] != '[') {
      const unsigned char c = static_cast<unsigned char>(text[end]);
      if (!(std::isalnum(c) || c == '_' || c == '-')) bad(std::string("unexpected character '") + text[end] + "'");
      ++end;
    }
    PathStep s;
    s.key = text.substr(i, end - i);
    p.steps.push_back(s);
    i = end;
    expect_key = false;
  }
  if (expect_key) bad("path ends with '.'");
  return p;
}

const std::string& ParameterPath::last_key() const {
  static const std::string kNone;
  return steps.back().is_index ? kNone : steps.back().key;
}

namespace {

std::vector<std::string> keys_of(const nlohmann::json& obj) {
  std::vector<std::string> k;
  for (auto it = obj.begin(); it != obj.end(); ++it) k.push_back(it.key());
  return k;
}

std::string prefix(const ParameterPath& path, std::size_t steps) {
  std::string s;
  for (std::size_t i = 0; i < steps; ++i) {
    const auto& st = path.steps[i];
    if (st.is_index && st.index == PathStep::kAll) {
      s.append("[*]");
    } else if (st.is_index) {
      s.push_back('[');
      s.append(std::to_string(st.index));
      s.push_back(']');
    } else {
      if (i) s.push_back('.');
      s.append(st.key);
    }
  }
  return s.empty() ? "the base document" : "'" + s + "'";
}

std::string check_from(const nlohmann::json& node, const ParameterPath& path, std::size_t i,
                       bool allow_new_last_key) {
  if (i == path.steps.size()) return "";
  const PathStep& s = path.steps[i];
  if (s.is_index) {
    if (!node.is_array()) return prefix(path, i) + " is not an array";
    if (s.index == PathStep::kAll) {
      if (node.empty()) return prefix(path, i) + " is an empty array";
      for (const auto& e : node)
        if (auto r = check_from(e, path, i + 1, allow_new_last_key); !r.empty()) return r;
      return "";
    }
    if (s.index >= node.size())
      return "index " + std::to_string(s.index) + " is out of range: " + prefix(path, i) + " has " +
             std::to_string(node.size()) + " elements";
    return check_from(node[s.index], path, i + 1, allow_new_last_key);
  }
  if (!node.is_object()) return prefix(path, i) + " is not an object";
  if (!node.contains(s.key)) {
    if (allow_new_last_key && i + 1 == path.steps.size()) return "";
    const auto keys = keys_of(node);
    std::string r = "key '" + s.key + "' does not exist in " + prefix(path, i);
    if (!keys.empty()) r += " (closest existing key: '" + closest(s.key, keys) + "')";
    return r;
  }
  return check_from(node[s.key], path, i + 1, allow_new_last_key);
}

void apply_from(nlohmann::json& node, const ParameterPath& path, std::size_t i,
                const nlohmann::json& value) {
  if (i == path.steps.size()) {
    node = value;
    return;
  }
  const PathStep& s = path.steps[i];
  if (s.is_index) {
    if (!node.is_array()) throw std::invalid_argument(visible(path.text) + ": " + prefix(path, i) + " is not an array");
    if (s.index == PathStep::kAll) {
      for (auto& e : node) apply_from(e, path, i + 1, value);
      return;
    }
    if (s.index >= node.size())
      throw std::invalid_argument(visible(path.text) + ": index " + std::to_string(s.index) +
                                  " out of range (" + std::to_string(node.size()) + " elements)");
    apply_from(node[s.index], path, i + 1, value);
    return;
  }
  if (!node.is_object()) throw std::invalid_argument(visible(path.text) + ": " + prefix(path, i) + " is not an object");
  if (i + 1 < path.steps.size() && !node.contains(s.key))
    throw std::invalid_argument(visible(path.text) + ": key '" + visible(s.key) + "' does not exist");
  apply_from(node[s.key], path, i + 1, value);
}

}  // namespace

std::string check_path(const nlohmann::json& doc, const ParameterPath& path, bool allow_new_last_key) {
  return check_from(doc, path, 0, allow_new_last_key);
}

void apply_path(nlohmann::json& doc, const ParameterPath& path, const nlohmann::json& value) {
  apply_from(doc, path, 0, value);
}

}  // namespace spinfin::studies
