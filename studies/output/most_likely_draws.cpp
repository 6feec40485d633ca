#include "studies/output/most_likely_draws.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>

#include "engine/core/atomic_file.hpp"
#include "studies/aggregate/likely_draw.hpp"
#include "studies/output/csv.hpp"
#include "studies/output/output_dir.hpp"
#include "studies/output/output_error.hpp"

namespace spinfin::studies {

namespace fs = std::filesystem;

bool has_most_likely_draws(const Study& study) {
  if (!is_random(study.design.type) || study.inner || !study.evaluator) return false;
  for (const OutputColumn& c : study.selected_outputs())
    if (c.boolean) return true;
  return false;
}

namespace {

// A parameter cell back as the JSON value the design drew: a number, or a choice's text.
nlohmann::json cell_json(std::string_view cell) {
  const std::string text = csv_unquote(cell);
  const nlohmann::json number = nlohmann::json::parse(text, nullptr, false);
  return number.is_number() || number.is_boolean() ? number : nlohmann::json(text);
}

struct Best {
  std::optional<std::size_t> status_column;  // the outcome's own validity (X_status), where the kind has it
  std::string status;                         // its cell in the chosen row
  std::optional<std::uint64_t> sample;
  double distance_sq = std::numeric_limits<double>::infinity();
  std::vector<nlohmann::json> values;
  std::vector<double> sigma;
  std::uint64_t count = 0;
};

std::string short_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", x);
  return text;
}

}  // namespace

nlohmann::ordered_json most_likely_draws(const Study& study, const fs::path& dir) {
  const std::vector<OutputColumn> outputs = study.selected_outputs();
  const std::size_t params = study.parameters.size(), first_output = 1 + params;
  const fs::path csv = dir / kResultsFile;
  std::ifstream in(csv, std::ios::binary);
  std::string line;
  if (!in || !std::getline(in, line) || line + "\n" != csv_header(study.columns()))
    throw OutputDirError(csv.string() + ": missing or not this study's results (header differs)");
  std::vector<Best> best(outputs.size());
  for (std::size_t k = 0; k < outputs.size(); ++k)
    for (std::size_t s = 0; s < outputs.size(); ++s)
      if (outputs[s].status && outputs[s].name == outputs[k].name + "_status") best[k].status_column = first_output + s;
  std::uint64_t rows = 0;
  std::vector<nlohmann::json> values(params);
  std::vector<double> sigma(params);
  while (std::getline(in, line)) {
    std::uint64_t index = 0;
    if (in.eof() || !leading_index(line, index) || index != rows)
      throw OutputDirError(csv.string() + ": incomplete or damaged at sample " + std::to_string(rows));
    ++rows;
    bool located = false, inside = true;
    double distance_sq = 0.0;
    for (std::size_t k = 0; k < outputs.size(); ++k) {
      if (!outputs[k].boolean || csv_field(line, first_output + k) != "true") continue;
      ++best[k].count;
      if (!located) {  // the row's place in standard-normal space, once
        for (std::size_t p = 0; p < params; ++p) values[p] = cell_json(csv_field(line, 1 + p));
        distance_sq = standard_normal_distance_sq(study.parameters, values, sigma);
        inside = std::isfinite(distance_sq);
        located = true;
      }
      if (inside && distance_sq < best[k].distance_sq) {
        best[k].sample = index, best[k].distance_sq = distance_sq, best[k].values = values, best[k].sigma = sigma;
        if (best[k].status_column) best[k].status = csv_field(line, *best[k].status_column);
      }
    }
  }
  if (rows != study.design.samples * (study.design.type == DesignType::sobol ? params + 2 : 1))
    throw OutputDirError(csv.string() + ": incomplete (" + std::to_string(rows) + " rows); finish the run with --resume first");
  nlohmann::ordered_json doc = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    if (!outputs[k].boolean) continue;
    nlohmann::ordered_json e;
    const Best& b = best[k];
    e["sample"] = b.sample ? nlohmann::ordered_json(*b.sample) : nlohmann::ordered_json();
    e["distance_sigma"] = b.sample ? nlohmann::ordered_json(std::sqrt(b.distance_sq)) : nlohmann::ordered_json();
    e["rows_with_outcome"] = b.count;
    // Whether this draw's outcome was decided in valid flow (docs/resonance-metrics.md).
    if (b.sample && b.status_column) e[outputs[k].name + "_status"] = b.status;
    e["rows"] = rows;
    nlohmann::ordered_json p = nlohmann::ordered_json::object();
    for (std::size_t i = 0; b.sample && i < params; ++i)
      p[study.parameters[i].column] = {{"value", b.values[i]}, {"sigma", b.sigma[i]}};
    e["parameters"] = std::move(p);
    if (b.sample) {
      const std::string folder = (dir / ("sample-" + std::to_string(*b.sample))).string();
      e["command"] = "spinfin sample " + dir.string() + " --index " + std::to_string(*b.sample) + " --out " + folder;
    }
    doc[outputs[k].name] = std::move(e);
  }
  return doc;
}

void write_most_likely_draws(const Study& study, const fs::path& dir) {
  write_file_atomically(dir / kMostLikelyDrawsFile, most_likely_draws(study, dir).dump(2) + "\n");
}

std::vector<std::string> most_likely_draw_lines(const nlohmann::ordered_json& draws) {
  std::vector<std::string> lines;
  for (const auto& [outcome, e] : draws.items()) {
    if (outcome != "lock_in" || e["sample"].is_null()) continue;  // the question asked; the file has every outcome
    std::string line = "most likely " + outcome + " draw: sample " + e["sample"].dump() + ", " +
                       short_number(e["distance_sigma"].get<double>()) + " sigma from the centre (";
    bool first = true;
    for (const auto& [name, p] : e["parameters"].items()) {
      line += (first ? "" : ", ") + name + " " + (p["value"].is_number() ? short_number(p["value"].get<double>()) : p["value"].dump()) +
              " (" + (p["sigma"].get<double>() >= 0 ? "+" : "") + short_number(p["sigma"].get<double>()) + " sigma)";
      first = false;
    }
    line += ")";
    if (e.contains(outcome + "_status")) {
      const std::string status = e[outcome + "_status"].get<std::string>();
      line += status == "ok" ? ", decided in valid flow" : ", decided under " + status;
    }
    lines.push_back(line + "; " + std::to_string(e["rows_with_outcome"].get<std::uint64_t>()) + " of " +
                    std::to_string(e["rows"].get<std::uint64_t>()) + " rows; re-fly: " + e["command"].get<std::string>());
  }
  return lines;
}

}  // namespace spinfin::studies
