#include "studies/spec/json_file.hpp"

#include <fstream>
#include <system_error>
#include <vector>

#include "studies/spec/spec_error.hpp"

namespace spinfin::studies {

namespace fs = std::filesystem;

namespace {

// Where the parser is, as a JSON pointer, from the parser's callback events: a frame per open
// array or object, the index or key of the child being read.
class PointerTracker {
 public:
  void key(const std::string& k) { frames_.back().key = k; }
  void open() {
    const std::string token = child_token();
    frames_.push_back({token, false, 0, {}});
  }
  void open_array() {
    open();
    frames_.back().array = true;
  }
  void close() {
    frames_.pop_back();
    value();
  }
  void value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().count;
  }
  std::size_t depth() const { return frames_.size(); }
  // The pointer of the value being read next (or just read).
  std::string pointer() const {
    std::string p;
    for (std::size_t i = 1; i < frames_.size(); ++i) p += "/" + frames_[i].token;
    if (!frames_.empty()) p += "/" + child_token();
    return p;
  }

 private:
  struct Frame {
    std::string token;  // this container's key or index in its parent
    bool array;
    std::size_t count;  // array: elements read so far
    std::string key;    // object: the key being read
  };
  std::string child_token() const {
    if (frames_.empty()) return "";
    const Frame& f = frames_.back();
    if (f.array) return std::to_string(f.count);
    std::string k = f.key.size() > 40 ? f.key.substr(0, 40) + "..." : f.key;
    std::string escaped;  // RFC 6901
    for (const char c : k) escaped += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
    return escaped;
  }
  std::vector<Frame> frames_;
};

struct LimitBreach {
  std::string reason;
};

std::string where(const std::string& source, const std::string& inner) {
  return "'" + source + "'" + (inner.empty() ? "" : " at " + inner);
}

// The limits are checked by a SAX pass that builds nothing, then the text is parsed by the plain
// DOM parser: both linear. (nlohmann's callback parser, which could check them in one pass, scans
// the enclosing array for discarded values after every object: a list of a million objects took
// minutes.) The pass also knows the JSON pointer where a limit or a syntax error is met.
class LimitChecker final : public nlohmann::json_sax<nlohmann::json> {
 public:
  bool null() override { return scalar(); }
  bool boolean(bool) override { return scalar(); }
  bool number_integer(number_integer_t) override { return scalar(); }
  bool number_unsigned(number_unsigned_t) override { return scalar(); }
  bool number_float(number_float_t, const string_t&) override { return scalar(); }
  bool string(string_t& s) override {
    check_string(s, "a string");
    return scalar();
  }
  bool binary(binary_t&) override { return scalar(); }
  bool start_object(std::size_t) override {
    open();
    at_.open();
    return true;
  }
  bool key(string_t& k) override {
    at_.key(k);
    check_string(k, "a key");
    return true;
  }
  bool end_object() override {
    at_.close();
    return true;
  }
  bool start_array(std::size_t) override {
    open();
    at_.open_array();
    return true;
  }
  bool end_array() override {
    at_.close();
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    error_ = e.what();
    syntax_ = e.id / 100 == 1;  // parse_error.1xx; out_of_range.406 is a number beyond a double
    return false;
  }

  std::string pointer() const { return at_.pointer(); }
  const std::string& error() const { return error_; }
  bool syntax_error() const { return syntax_; }

 private:
  bool scalar() {
    at_.value();
    return true;
  }
  void open() const {
    if (at_.depth() >= static_cast<std::size_t>(kMaxJsonDepth))
      throw LimitBreach{"arrays and objects nested deeper than " + std::to_string(kMaxJsonDepth) + " levels"};
  }
  static void check_string(const std::string& s, const char* what) {
    if (s.size() > kMaxJsonStringBytes)
      throw LimitBreach{std::string(what) + " of " + std::to_string(s.size()) + " bytes, more than the " +
                        std::to_string(kMaxJsonStringBytes) + "-byte limit of a JSON string"};
  }
  PointerTracker at_;
  std::string error_;
  bool syntax_ = false;
};

std::string without_exception_id(std::string what) {  // "[json.exception.parse_error.101] parse error at ..."
  if (const auto pos = what.find("] "); pos != std::string::npos) what = what.substr(pos + 2);
  return what;
}

template <class Json>
Json parse_limited(std::string_view text, const std::string& source, const std::string& ptr) {
  LimitChecker check;
  try {
    if (!nlohmann::json::sax_parse(text.begin(), text.end(), &check)) {
      if (check.syntax_error()) throw SpecError(ptr, "malformed JSON in '" + source + "': " + without_exception_id(check.error()));
      // e.g. "number overflow parsing '1e999'"
      throw SpecError(ptr, where(source, check.pointer()) + ": " + without_exception_id(check.error()) +
                               " (a number must fit a double)");
    }
  } catch (const LimitBreach& e) {
    throw SpecError(ptr, where(source, check.pointer()) + ": " + e.reason);
  }
  return Json::parse(text.begin(), text.end());
}

std::string read_bounded(const fs::path& file, const std::string& ptr) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || !fs::exists(st)) throw SpecError(ptr, "cannot read file '" + file.string() + "': no such file");
  if (fs::is_directory(st)) throw SpecError(ptr, "'" + file.string() + "' is a folder, not a JSON file");
  if (!fs::is_regular_file(st))
    throw SpecError(ptr, "'" + file.string() + "' is not a regular file (a device, pipe or socket is not read)");
  const auto size = fs::file_size(file, ec);
  if (!ec && size > kMaxJsonFileBytes)
    throw SpecError(ptr, "'" + file.string() + "' is " + std::to_string(size) + " bytes, more than the " +
                             std::to_string(kMaxJsonFileBytes >> 20) + " MiB limit of a JSON input");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SpecError(ptr, "cannot read file '" + file.string() + "'");
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxJsonFileBytes)  // grew while being read
      throw SpecError(ptr, "'" + file.string() + "' is more than the " + std::to_string(kMaxJsonFileBytes >> 20) +
                               " MiB limit of a JSON input");
  }
  return text;
}

}  // namespace

nlohmann::json parse_json_text(std::string_view text, const std::string& source, const std::string& ptr) {
  return parse_limited<nlohmann::json>(text, source, ptr);
}

nlohmann::json read_json_file(const fs::path& file, const std::string& ptr) {
  return parse_limited<nlohmann::json>(read_bounded(file, ptr), file.string(), ptr);
}

nlohmann::ordered_json read_ordered_json_file(const fs::path& file, const std::string& ptr) {
  return parse_limited<nlohmann::ordered_json>(read_bounded(file, ptr), file.string(), ptr);
}

}  // namespace spinfin::studies
