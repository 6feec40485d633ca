#pragma once
// Structure-aware mutations of a JSON input file (a study, vehicle, scenario or optimization
// file of configs/): the kinds of damage that broke the readers before (issue 11) — extreme and
// non-finite-looking numbers, wrong types, missing and misspelt keys, deep nesting, huge strings
// and arrays, "$file" references to devices and folders, torn or garbled text. Deterministic: the
// same seed document and generator state give the same mutant on every machine.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace spinfin::fuzz {

struct Mutant {
  std::string text;                // the file to feed the reader
  std::vector<std::string> edits;  // what was done, e.g. "/vehicle/fins/0/cant_deg: number 1e+308"
};

// One to three stacked edits of `seed` (a parsed configs/ file).
Mutant mutate_json(const nlohmann::ordered_json& seed, std::mt19937_64& rng);

// An integer in [0, n) from `rng` (n > 0); the standard distributions are not portable between
// standard libraries, this is.
std::size_t pick(std::mt19937_64& rng, std::size_t n);

}  // namespace spinfin::fuzz
