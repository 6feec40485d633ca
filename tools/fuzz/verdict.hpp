#pragma once
// What a fuzzed input did, judged by the contract of issue 11: an input is read or refused with
// one clear error (std::invalid_argument, exit 2); anything else — another exception type, a
// crash, a hang, a non-finite number reported as ok, an error message of many lines — is a bug.
#include <functional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace spinfin::fuzz {

enum class Verdict { accepted, rejected, failed };

struct Outcome {
  Verdict verdict = Verdict::failed;
  std::string detail;  // the error text, or why the outcome is a bug
};

// Runs `read` in this process: returning is accepted, a std::invalid_argument with a non-empty
// message is rejected, any other exception failed.
Outcome judge_reader(const std::function<void()>& read);

// A finished `spinfin` command: exit 0 with a JSON document on stdout that has no null (a NaN or
// infinity printed by nlohmann) unless its "status" says the numbers are not to be trusted or the
// key is one documented as absent-when-null (`fins`: "planform" without a planform, "fin_fourier"
// without fins); or
// exit 2 with nothing on stdout and one "spinfin: error: " line of at most `max_error_chars`.
// Anything else (exit 1, a signal, a timeout) failed.
Outcome judge_command(int exit_code, const std::string& out, const std::string& err,
                      std::size_t max_error_chars = 1100,
                      const std::set<std::string>& absent_when_null = {"planform", "fin_fourier"});

}  // namespace spinfin::fuzz
