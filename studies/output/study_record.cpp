#include "studies/output/study_record.hpp"

#include "studies/output/output_dir.hpp"
#include "studies/output/output_error.hpp"
#include "studies/spec/hash.hpp"
#include "studies/spec/json_file.hpp"

namespace spinfin::studies {

namespace fs = std::filesystem;

Study study_of_record(const nlohmann::json& record, const fs::path& where) {
  const std::string recorded = record.value("study_hash", "");
  Study study;
  try {
    study = parse_study(record.at("study"));
  } catch (const std::exception& e) {
    throw OutputDirError(where.string() + ": its study no longer parses (" + e.what() + ")");
  }
  if (hash_text(study.hash) != recorded)
    throw OutputDirError(where.string() + ": its study reads back as " + hash_text(study.hash) + ", not the recorded " +
                         recorded + " (written by spinfin " + record.value("spinfin_version", "?") + "?)");
  return study;
}

Study load_output_study(const fs::path& dir) {
  const fs::path file = dir / kStudyFile;
  nlohmann::json record;
  try {
    record = read_json_file(file, "");
  } catch (const std::exception& e) {
    throw OutputDirError(file.string() + ": missing or unreadable (" + e.what() + "); not a spinfin study folder");
  }
  return study_of_record(record, file);
}

}  // namespace spinfin::studies
