#include "studies/optimize/run_tradeoff.hpp"

#include <chrono>
#include <fstream>
#include <sstream>

#include "engine/core/atomic_file.hpp"
#include "studies/optimize/run_chance.hpp"
#include "studies/output/csv.hpp"
#include "studies/output/output_error.hpp"
#include "studies/output/output_lock.hpp"
#include "studies/spec/hash.hpp"
#include "studies/spec/json_file.hpp"

namespace spinfin::studies {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

// The file with every chance constraint at `target` and no sweep.
OptimizationSpec at_target(const OptimizationSpec& spec, double target) {
  nlohmann::json doc = spec.source;
  for (auto& c : doc["constraints"])
    if (c.contains("probability_max")) c["probability_max"] = target;
  doc["chance"].erase("sweep");
  return parse_optimization(doc, spec.source_dir);
}

std::string target_folder(double target) {
  std::string name = "target-";
  append_number(name, target);
  return name;
}

void check_folder(const fs::path& dir, const std::string& hash, bool resume) {
  if (holds_no_results(dir)) return;
  nlohmann::json old;
  try {
    old = read_json_file(dir / kTradeoffRecordFile, "");
  } catch (const std::exception&) {
    throw OutputDirError("--out " + dir.string() + " is not empty and holds no spinfin trade curve (no readable " +
                         kTradeoffRecordFile + "); choose another --out folder or empty this one");
  }
  if (!old.is_object() || old.value("sweep_hash", "") != hash)
    throw OutputDirError("--out " + dir.string() + " holds another sweep; choose another --out folder, or delete it to replace it");
  if (!resume)
    throw OutputDirError("--out " + dir.string() + " already holds this sweep; pass --resume to continue it, or delete it to start over");
}

}  // namespace

OptimizeSummary run_tradeoff(const OptimizationSpec& spec, const OptimizeOptions& options, OptimizeProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string hash = hash_text(spec.hash);
  const std::vector<double>& targets = spec.chance->sweep;
  Json record = {{"sweep_hash", hash}, {"targets", targets}, {"objective", spec.terms[spec.settings.objective.metric].column},
                 {"limits", Json::object()}, {"complete", false}};
  for (const Term& t : spec.terms)
    if (t.chance && !t.chance->boolean) record["limits"][t.output] = t.chance->threshold;
  const OutputLock lock = OutputLock::folder(options.out_dir);  // the sweep's; each target's run locks its own folder
  check_folder(options.out_dir, hash, options.resume);
  fs::create_directories(options.out_dir);
  write_file_atomically(options.out_dir / kTradeoffRecordFile, record.dump(2) + "\n");
  const OptimizerSettings& s = spec.settings;
  std::vector<std::string> columns = {"target", "certified"};
  for (const auto& v : s.variables) columns.push_back(v.name);
  columns.insert(columns.end(), {spec.terms[s.objective.metric].column, "upper_bound", "failures", "fresh_samples"});
  std::vector<std::string> peaks;
  for (const Term& t : spec.terms)
    if (t.chance && !t.chance->boolean) peaks.push_back(t.output), columns.push_back("max_" + t.output);
  columns.push_back("note");
  std::string csv = csv_header(columns);
  OptimizeSummary summary;
  std::uint64_t certified = 0;
  for (const double target : targets) {
    const OptimizationSpec one = at_target(spec, target);
    OptimizeOptions o = options;
    o.out_dir = options.out_dir / target_folder(target);
    o.resume = options.resume && fs::exists(o.out_dir);
    const OptimizeSummary r = run_chance_optimization(one, o, progress);
    summary.evaluations += r.evaluations, summary.replayed += r.replayed;
    summary.answer.push_back("target " + target_folder(target).substr(7) + ":");
    for (const auto& line : r.answer) summary.answer.push_back("  " + line);
    const nlohmann::json best = read_json_file(o.out_dir / "best.json", "");
    const nlohmann::json& design = best["best"];
    const nlohmann::json& c = best["certificate"];
    std::string row;
    append_number(row, target);
    row += best["certified"].get<bool>() ? ",true" : ",false";
    for (const auto& v : s.variables) row += ',', append_number(row, design.is_null() ? NAN : design["variables"][v.name].get<double>());
    row += ',', append_number(row, design.is_null() || design["objective"].is_null() ? NAN : design["objective"].get<double>());
    const auto field = [&](const char* key) { return c.is_null() ? NAN : c[key].get<double>(); };
    row += ',', append_number(row, field("upper_bound"));
    row += ',', append_number(row, field("failures"));
    row += ',', append_number(row, field("fresh_samples"));
    for (const auto& p : peaks) {
      const bool has = !c.is_null() && c["fresh_max"].contains(p) && c["fresh_max"][p].is_number();
      row += ',', append_number(row, has ? c["fresh_max"][p].get<double>() : NAN);
    }
    row += ',';
    append_text(row, best.value("note", ""));
    csv += row + "\n";
    certified += best["certified"].get<bool>() ? 1 : 0;
    if (best["certified"].get<bool>() && (!summary.feasible || r.best_objective < summary.best_objective))
      summary.feasible = true, summary.best_objective = r.best_objective;
  }
  record["complete"] = true;
  record["certified_targets"] = certified;
  write_files_atomically({{options.out_dir / kTradeoffFile, csv}, {options.out_dir / kTradeoffRecordFile, record.dump(2) + "\n"}});
  summary.answer.push_back(std::to_string(certified) + " of " + std::to_string(targets.size()) + " targets certified: " +
                           (options.out_dir / kTradeoffFile).string());
  // A curve is an answer when at least one of its points is certified.
  summary.certified = certified > 0;
  summary.verdict = "trade curve (" + std::to_string(certified) + " of " + std::to_string(targets.size()) + " targets certified)";
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return summary;
}

}  // namespace spinfin::studies
