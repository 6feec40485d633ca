#pragma once
// Reading one JSON object of a scenario file: typed values with ranges, and unknown keys as
// errors. Every error is std::invalid_argument "<JSON pointer>: <reason> (value: ...)", which the
// CLI turns into exit 2.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "studies/spec/spec_error.hpp"

namespace spinfin::studies::scenario_json {

using nlohmann::json;

inline constexpr double kInf = HUGE_VAL;

[[noreturn]] inline void fail(const std::string& ptr, const std::string& why, const json* value = nullptr) {
  std::string msg = (ptr.empty() ? std::string("/") : ptr) + ": " + why;
  if (value != nullptr) msg += " (value: " + short_dump(*value) + ")";  // a long value is cut
  throw std::invalid_argument(visible(msg));
}

// Reads one JSON object, remembering which keys were used so that unknown keys are errors.
class Reader {
 public:
  Reader(const json& j, std::string ptr) : j_(j), ptr_(std::move(ptr)) {
    if (!j_.is_object()) fail(ptr_, "expected an object", &j_);
  }
  ~Reader() = default;
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  bool has(const std::string& key) const { return j_.contains(key); }
  std::string at(const std::string& key) const { return ptr_ + "/" + key; }

  // A finite number within [lo, hi] (open ends when asked); default when absent.
  double number(const std::string& key, double fallback, double lo = -HUGE_VAL,
                double hi = HUGE_VAL, bool open_lo = false) {
    used_.push_back(key);
    if (!j_.contains(key)) return fallback;
    return checked(key, lo, hi, open_lo);
  }
  double required_number(const std::string& key, double lo = -HUGE_VAL, double hi = HUGE_VAL,
                         bool open_lo = false) {
    used_.push_back(key);
    if (!j_.contains(key)) fail(at(key), "required number is missing");
    return checked(key, lo, hi, open_lo);
  }
  // A whole number within [lo, hi] (a count of nodes or steps); default when absent.
  std::int64_t integer(const std::string& key, std::int64_t fallback, std::int64_t lo, std::int64_t hi) {
    used_.push_back(key);
    if (!j_.contains(key)) return fallback;
    const double x = checked(key, static_cast<double>(lo), static_cast<double>(hi), false);
    if (x != std::floor(x)) fail(at(key), "expected a whole number", &j_[key]);
    return static_cast<std::int64_t>(x);  // within [lo, hi]: exact
  }
  bool boolean(const std::string& key, bool fallback) {
    used_.push_back(key);
    if (!j_.contains(key)) return fallback;
    if (!j_[key].is_boolean()) fail(at(key), "expected true or false", &j_[key]);
    return j_[key].get<bool>();
  }
  std::string text(const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& allowed = {}) {
    used_.push_back(key);
    if (!j_.contains(key)) return fallback;
    if (!j_[key].is_string()) fail(at(key), "expected a string", &j_[key]);
    const std::string s = j_[key].get<std::string>();
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(at(key), "unknown choice, allowed: " + list, &j_[key]);
    }
    return s;
  }
  const json* child(const std::string& key) {
    used_.push_back(key);
    return j_.contains(key) ? &j_[key] : nullptr;
  }
  void finish() const {
    for (const auto& [k, v] : j_.items())
      if (std::find(used_.begin(), used_.end(), k) == used_.end()) {
        std::string list;
        for (const auto& u : used_) list += (list.empty() ? "" : ", ") + u;
        fail(at(excerpt(k)), "unknown key (valid keys: " + list + ")");
      }
  }

 private:
  double checked(const std::string& key, double lo, double hi, bool open_lo) const {
    const json& v = j_[key];
    if (!v.is_number()) fail(at(key), "expected a number", &v);
    const double x = v.get<double>();
    if (!std::isfinite(x) || x > hi || (open_lo ? x <= lo : x < lo)) {
      std::ostringstream r;
      r << "outside the allowed range " << (open_lo ? "(" : "[") << lo << ", " << hi << "]";
      fail(at(key), r.str(), &v);
    }
    return x;
  }
  const json& j_;
  std::string ptr_;
  std::vector<std::string> used_;
};

}  // namespace spinfin::studies::scenario_json
