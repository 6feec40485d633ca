#include "tools/fuzz/verdict.hpp"

#include <exception>
#include <stdexcept>
#include <typeinfo>

namespace spinfin::fuzz {

namespace {

// The JSON pointer of the first null in `j`, or "" when there is none (JSON has no NaN: nlohmann
// writes a non-finite double as null, so a null in an output is a non-finite number).
std::string first_null(const nlohmann::json& j, const std::set<std::string>& absent_when_null, const std::string& at = "") {
  if (j.is_null()) return at.empty() ? "/" : at;
  if (j.is_object())
    for (const auto& item : j.items()) {
      if (item.value().is_null() && absent_when_null.count(item.key())) continue;
      if (auto p = first_null(item.value(), absent_when_null, at + "/" + item.key()); !p.empty()) return p;
    }
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i)
      if (auto p = first_null(j[i], absent_when_null, at + "/" + std::to_string(i)); !p.empty()) return p;
  return "";
}

}  // namespace

Outcome judge_reader(const std::function<void()>& read) {
  try {
    read();
    return {Verdict::accepted, ""};
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).empty()) return {Verdict::failed, "std::invalid_argument without a message"};
    return {Verdict::rejected, e.what()};
  } catch (const std::exception& e) {
    return {Verdict::failed, std::string("exception ") + typeid(e).name() + ": " + e.what()};
  } catch (...) {
    return {Verdict::failed, "non-standard exception"};
  }
}

Outcome judge_command(int exit_code, const std::string& out, const std::string& err, std::size_t max_error_chars,
                      const std::set<std::string>& absent_when_null) {
  if (exit_code == 2) {
    if (!out.empty()) return {Verdict::failed, "exit 2 with output on stdout"};
    if (err.rfind("spinfin: error: ", 0) != 0) return {Verdict::failed, "exit 2 without 'spinfin: error: ': " + err.substr(0, 200)};
    if (err.find('\n') != err.size() - 1) return {Verdict::failed, "error of more than one line: " + err.substr(0, 200)};
    if (err.size() > max_error_chars) return {Verdict::failed, "error line of " + std::to_string(err.size()) + " characters"};
    return {Verdict::rejected, err.substr(0, err.size() - 1)};
  }
  if (exit_code != 0)
    return {Verdict::failed, "exit " + std::to_string(exit_code) + ": " + err.substr(0, 300)};
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(out);
  } catch (const nlohmann::json::exception&) {
    return {Verdict::failed, "exit 0 but stdout is not JSON: " + out.substr(0, 200)};
  }
  const bool trusted = !j.is_object() || !j.contains("status") || j["status"] == "ok";
  if (const std::string p = first_null(j, absent_when_null); trusted && !p.empty())
    return {Verdict::failed, "non-finite number (null) at " + p + " under status ok"};
  return {Verdict::accepted, ""};
}

}  // namespace spinfin::fuzz
