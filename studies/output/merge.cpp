#include "studies/output/merge.hpp"

#include <fstream>
#include <map>

#include <nlohmann/json.hpp>

#include "studies/output/csv.hpp"
#include "engine/core/atomic_file.hpp"
#include "studies/output/output_dir.hpp"
#include "studies/output/output_lock.hpp"
#include "studies/output/study_record.hpp"
#include "studies/output/most_likely_draws.hpp"
#include "studies/output/sensitivity_csv.hpp"
#include "studies/output/summary_csv.hpp"
#include "studies/spec/json_file.hpp"

namespace spinfin::studies {

namespace fs = std::filesystem;

namespace {

struct ShardDir {
  fs::path dir;
  nlohmann::ordered_json record;
  std::uint64_t index = 0, count = 1, first = 0, end = 0;
};

ShardDir read_shard(const fs::path& dir) {
  ShardDir s;
  s.dir = dir;
  if (const auto holder = OutputLock::holder_of_folder(dir))
    throw OutputDirError(dir.string() + " is still being written by " + *holder + "; merge it when that run ends");
  if (!fs::exists(dir / kStudyFile)) throw OutputDirError(dir.string() + ": no " + std::string(kStudyFile) + " (not a spinfin study output)");
  try {
    s.record = read_ordered_json_file(dir / kStudyFile, "");
    const std::uint64_t total = s.record.at("samples").get<std::uint64_t>();
    if (s.record.contains("shard")) {
      const auto& sh = s.record["shard"];
      s.index = sh.at("index").get<std::uint64_t>(), s.count = sh.at("count").get<std::uint64_t>();
      s.first = sh.at("first").get<std::uint64_t>(), s.end = sh.at("end").get<std::uint64_t>();
    } else {
      s.first = 0, s.end = total;
    }
    s.record.at("study_hash").get<std::string>();
  } catch (const std::exception& e) {
    throw OutputDirError(dir.string() + "/" + kStudyFile + ": unreadable (" + e.what() + ")");
  }
  return s;
}

}  // namespace

MergeSummary merge_outputs(const std::vector<fs::path>& dirs, const fs::path& out) {
  if (dirs.empty()) throw OutputDirError("merge: no shard folders given");
  std::map<std::uint64_t, ShardDir> shards;
  std::string hash;
  std::uint64_t count = 0;
  for (const auto& d : dirs) {
    ShardDir s = read_shard(d);
    const std::string h = s.record["study_hash"].get<std::string>();
    if (hash.empty()) hash = h, count = s.count;
    if (h != hash)
      throw OutputDirError(d.string() + " holds another study (" + h + ") than " + dirs.front().string() + " (" + hash + ")");
    require_sampling_scheme(s.record, d.string(), "merging would mix two sample sets; run that shard again with this spinfin");
    if (s.count != count)
      throw OutputDirError(d.string() + " is a shard of " + std::to_string(s.count) + ", " + dirs.front().string() +
                           " of " + std::to_string(count));
    const auto [it, fresh] = shards.emplace(s.index, s);
    if (!fresh)
      throw OutputDirError("shard " + std::to_string(s.index) + "/" + std::to_string(count) + " is given twice: " +
                           it->second.dir.string() + " and " + d.string());
  }
  for (std::uint64_t i = 0; i < count; ++i)
    if (!shards.count(i))
      throw OutputDirError("shard " + std::to_string(i) + "/" + std::to_string(count) + " is missing; run it with "
                           "`spinfin study STUDY.json --out DIR --shard " + std::to_string(i) + "/" + std::to_string(count) + "`");

  const ShardDir& head = shards.begin()->second;
  nlohmann::ordered_json merged = head.record;
  merged.erase("shard");
  std::string header;
  for (std::size_t i = 0; i < merged["columns"].size(); ++i) {
    if (i) header += ',';
    append_text(header, merged["columns"][i].get<std::string>());
  }
  header += '\n';

  // A failed merge leaves --out as it was: no stray temporary file, no new empty folder (the
  // lock is released, and its file removed, before the cleanup removes the folder).
  const bool created = !fs::exists(out);
  struct RemoveIfCreated {
    fs::path dir;
    bool armed;
    ~RemoveIfCreated() {
      std::error_code ec;
      if (armed) fs::remove(dir, ec);  // only if empty
    }
  } cleanup{out, created};
  const OutputLock lock = OutputLock::folder(out);
  if (!holds_no_results(out)) {
    nlohmann::json o;
    try {
      o = read_json_file(out / kStudyFile, "");
    } catch (const std::exception&) {
      throw OutputDirError("--out " + out.string() + " is not empty and holds no spinfin study; choose another folder");
    }
    if (o.value("study_hash", "") != hash || o.contains("shard"))
      throw OutputDirError("--out " + out.string() + " holds other results; choose another folder or delete it");
  }
  AtomicFile csv(out / kResultsFile);
  csv.write(header);
  MergeSummary summary;
  std::uint64_t expected = 0;
  std::string line;
  for (const auto& [index, s] : shards) {
    const std::string where = s.dir.string() + "/" + kResultsFile;
    std::ifstream in(s.dir / kResultsFile, std::ios::binary);
    if (!in) throw OutputDirError(where + ": missing");
    if (!std::getline(in, line) || line + "\n" != header) throw OutputDirError(where + ": header differs from the study's");
    if (s.first != expected) throw OutputDirError(where + ": shard starts at sample " + std::to_string(s.first));
    while (std::getline(in, line)) {
      std::uint64_t i = 0;
      if (in.eof() || !leading_index(line, i) || i != expected || i >= s.end) {
        throw OutputDirError(where + ": incomplete or damaged at sample " + std::to_string(expected) +
                             "; finish it with `spinfin study STUDY.json --out " + s.dir.string() + " --shard " +
                             std::to_string(index) + "/" + std::to_string(count) + " --resume`");
      }
      csv.write(line);
      csv.write("\n");
      ++expected;
    }
    if (expected != s.end) {
      throw OutputDirError(where + ": " + std::to_string(expected - s.first) + " of " + std::to_string(s.end - s.first) +
                           " rows; finish it with `spinfin study STUDY.json --out " + s.dir.string() + " --shard " +
                           std::to_string(index) + "/" + std::to_string(count) + " --resume`");
    }
    ++summary.shards;
  }
  csv.finish();
  AtomicFile record(out / kStudyFile);
  record.write(merged.dump(2) + "\n");
  record.finish();
  csv.commit();
  record.commit();
  cleanup.armed = false;
  summary.rows = expected;
  // A nested study's summary.csv, from the merged rows: the same bytes as a single run's.
  if (merged["study"]["design"].contains("inner")) write_summary_csv(study_of_record(merged, head.dir / kStudyFile), out);
  // A sobol study's sensitivity.csv, the same way.
  if (merged["study"]["design"].value("type", "") == "sobol")
    write_sensitivity_csv(study_of_record(merged, head.dir / kStudyFile), out);
  if (const Study s = study_of_record(merged, head.dir / kStudyFile); has_most_likely_draws(s)) write_most_likely_draws(s, out);
  return summary;
}

}  // namespace spinfin::studies
