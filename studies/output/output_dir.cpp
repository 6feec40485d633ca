#include "studies/output/output_dir.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "engine/core/atomic_file.hpp"
#include "studies/aggregate/outcome_trust.hpp"
#include "spinfin/version.hpp"
#include "studies/design/design.hpp"
#include "studies/output/column_units.hpp"
#include "studies/output/csv.hpp"
#include "studies/output/output_lock.hpp"
#include "studies/spec/hash.hpp"
#include "studies/spec/json_file.hpp"

namespace spinfin::studies {

namespace fs = std::filesystem;

nlohmann::ordered_json study_record(const Study& study, const Shard& shard, std::uint64_t total) {
  nlohmann::ordered_json r;
  r["spinfin_version"] = kVersion;
  r["study_hash"] = hash_text(study.hash);
  r["sampling_scheme"] = kSamplingScheme;
  r["samples"] = total;
  if (shard.sharded()) {
    const auto [first, end] = shard.slice(total);
    r["shard"] = {{"index", shard.index}, {"count", shard.count}, {"first", first}, {"end", end}};
  }
  r["columns"] = study.columns();
  r["column_units"] = column_units(study);
  if (!study.warnings.empty()) r["warnings"] = study.warnings;  // legal but unusual values (docs/studies.md)
  r["study"] = nlohmann::ordered_json::parse(study.resolved.dump());
  return r;
}

void require_sampling_scheme(const nlohmann::json& record, const std::string& dir, const std::string& remedy) {
  const nlohmann::json scheme = record.contains("sampling_scheme") ? record["sampling_scheme"] : nlohmann::json(1);
  if (scheme == kSamplingScheme) return;
  throw OutputDirError(dir + " holds samples drawn by sampling scheme " + scheme.dump() + ", this spinfin draws scheme " +
                       std::to_string(kSamplingScheme) + " (same study and seed, other values): " + remedy);
}

OutputDir::OutputDir(const Study& study, const Shard& shard, std::uint64_t total, fs::path dir)
    : study_(study), shard_(shard), total_(total), dir_(std::move(dir)) {}

OutputDir::~OutputDir() {
  if (csv_ != nullptr) std::fclose(csv_);
}

std::uint64_t OutputDir::prepare(bool resume) {
  const std::string d = dir_.string();
  const fs::path study_file = dir_ / kStudyFile, csv_file = dir_ / kResultsFile;
  const auto [first, end] = shard_.slice(total_);
  if (fs::exists(dir_) && !fs::is_directory(dir_)) throw OutputDirError("--out " + d + " exists and is not a folder");
  const bool exists_nonempty = !holds_no_results(dir_);
  std::uint64_t next = first;
  if (exists_nonempty) {
    nlohmann::json old;
    try {
      old = read_json_file(study_file, "");
    } catch (const std::exception&) {
      throw OutputDirError("--out " + d + " is not empty and holds no spinfin study (no readable " + kStudyFile +
                           "); choose another --out folder or empty this one");
    }
    const std::string old_hash = old.value("study_hash", "");
    if (old_hash != hash_text(study_.hash))
      throw OutputDirError("--out " + d + " holds results of a different study (" + old_hash + ", this study is " +
                           hash_text(study_.hash) + "); choose another --out folder, or delete " + d +
                           " to replace them");
    require_sampling_scheme(old, "--out " + d, "resuming would mix two sample sets; run into another --out folder, or delete " +
                                                   d + " to start over");
    const nlohmann::json old_shard = old.contains("shard") ? old["shard"] : nlohmann::json();
    const std::string old_shard_text =
        old_shard.is_object() ? std::to_string(old_shard.value("index", 0)) + "/" + std::to_string(old_shard.value("count", 1)) : "0/1";
    if (old_shard_text != shard_.text())
      throw OutputDirError("--out " + d + " holds shard " + old_shard_text + " of this study, not " + shard_.text() +
                           "; use the matching --shard or another --out folder");
    if (!resume)
      throw OutputDirError("--out " + d + " already holds results of this study; pass --resume to continue it "
                           "(or to confirm it is complete), or delete " + d + " to start over");
    if (fs::exists(csv_file)) next = resume_point(csv_file);
  }
  fs::create_directories(dir_);
  if (!exists_nonempty) write_file_atomically(study_file, study_record(study_, shard_, total_).dump(2) + "\n");
  if (next == first) {  // (re)start results.csv with its header
    write_file_atomically(csv_file, csv_header(study_.columns()));
  }
  // O_NOFOLLOW: rows are never appended through a link to a file outside DIR.
  const int fd = ::open(csv_file.c_str(), O_WRONLY | O_APPEND | O_NOFOLLOW | O_CLOEXEC);
  if (fd >= 0) csv_ = ::fdopen(fd, "ab");
  if (csv_ == nullptr) {
    const int error = errno;
    if (fd >= 0) ::close(fd);
    if (error == ELOOP) refuse_symlink(csv_file, "--out " + d + ": " + csv_file.string());
    throw WriteError("cannot open " + csv_file.string() + " for appending: " + std::strerror(error));
  }
  return next;
}

void OutputDir::note_cache_evictions(const CacheStats& cache) const {
  nlohmann::ordered_json record = study_record(study_, shard_, total_);
  record["cache"] = {{"byte_cap", cache.byte_cap}, {"peak_bytes", cache.peak_bytes}, {"builds", cache.builds},
                     {"evictions", cache.evictions},
                     {"note", "the shared tables of this run exceeded the cache's byte cap: " + std::to_string(cache.evictions) +
                                  " were dropped and rebuilt when needed again (same rows, more build time); "
                                  "a larger --cache-cap-mb avoids it"}};
  write_file_atomically(dir_ / kStudyFile, record.dump(2) + "\n");
}

// Index after the last complete row; cuts off a partial last line. Refuses a damaged file.
std::uint64_t OutputDir::resume_point(const fs::path& csv) {
  const auto [first, end] = shard_.slice(total_);
  const std::string header = csv_header(study_.columns());
  std::ifstream in(csv, std::ios::binary);
  std::string line;
  std::uint64_t good_bytes = 0, expected = first, not_ok = 0;
  const std::vector<OutputColumn> outputs = study_.evaluator ? study_.selected_outputs() : std::vector<OutputColumn>{};
  const std::size_t first_output = study_.columns().size() - 2 - outputs.size();  // ..., outputs, status, message
  std::vector<std::size_t> all(outputs.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  const UntrustedCounter untrusted(outputs, all);  // the runner's count, from the lines written
  bool first_line = true;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no newline: the partial line of a killed run
    if (first_line) {
      if (line + "\n" != header)
        throw OutputDirError(csv.string() + ": the header does not match this study; delete the folder to start over");
      first_line = false;
    } else {
      std::uint64_t index = 0;
      if (!leading_index(line, index) || index != expected)
        throw OutputDirError(csv.string() + ": row " + std::to_string(expected - first + 1) +
                             " is not sample " + std::to_string(expected) + "; the file is damaged, delete the folder to start over");
      ++expected;
      not_ok += untrusted.count(read_row(line, first_output, outputs));
    }
    good_bytes += line.size() + 1;
  }
  in.close();
  if (first_line) return first;  // not even a complete header: restart the file
  if (expected > end) throw OutputDirError(csv.string() + ": more rows than this shard holds; the file is damaged");
  fs::resize_file(csv, good_bytes);
  resumed_not_ok_ = not_ok;
  return expected;
}

void OutputDir::write(std::string_view lines, std::uint64_t) {
  if (std::fwrite(lines.data(), 1, lines.size(), csv_) != lines.size() || std::fflush(csv_) != 0)
    throw WriteError("cannot write " + (dir_ / kResultsFile).string() + ": " + std::strerror(errno) +
                     " (the rows before it are intact: --resume continues after the last complete row)");
}

}  // namespace spinfin::studies
