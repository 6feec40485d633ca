#pragma once
// Errors in a study file. Every one names the JSON pointer of the offending value, the value
// itself and the reason, e.g. "/parameters/2/range: empty range (value: {"count":0,...})".
// It derives from std::invalid_argument so the CLI reports it on one line with exit code 2.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace spinfin::studies {

class SpecError : public std::invalid_argument {
 public:
  SpecError(std::string pointer, std::string reason, const nlohmann::json* value = nullptr);
  const std::string& pointer() const { return pointer_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string pointer_;
  std::string reason_;
};

// The same error at another pointer, e.g. an error of a study embedded in a larger file
// ("/parameters/0/path: ..." read as "/samples/parameters/0/path: ..."); the reason and the
// value it quotes are kept.
SpecError relocated(const SpecError& e, const std::string& pointer);

// Compact dump for messages, shortened to about `max_chars`; a number that is not finite reads
// inf, -inf or nan (JSON would print null).
std::string short_dump(const nlohmann::json& j, std::size_t max_chars = 60);
// `text` with every control character (a NUL in a key or a file name, a newline, ...) written
// visibly as \u00XX: an error message is one line, and a NUL would end it early.
std::string visible(std::string_view text);
// `text` itself, or its first `max_chars` characters and "..." (a key named in a message).
std::string excerpt(std::string_view text, std::size_t max_chars = 60);

// Levenshtein distance (a swapped pair counts 1), and the candidate closest to `word` ("" when
// there are none; bounded in the lengths and the number of candidates it compares).
std::size_t edit_distance(std::string_view a, std::string_view b);
std::string closest(std::string_view word, const std::vector<std::string>& candidates);

// "unknown key 'x' (closest valid key: 'y'; valid keys: a, b, c)".
std::string unknown_key_reason(std::string_view key, const std::vector<std::string>& valid);

}  // namespace spinfin::studies
