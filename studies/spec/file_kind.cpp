#include "studies/spec/file_kind.hpp"

#include "studies/spec/spec_error.hpp"

namespace spinfin::studies {

namespace {

const char* what(FileKind k) {
  switch (k) {
    case FileKind::study: return "a study";
    case FileKind::optimization: return "an optimization";
    case FileKind::scenario: return "a flight scenario";
    case FileKind::vehicle: return "a vehicle description";
    case FileKind::unknown: break;
  }
  return "an unknown document";
}

// Which command takes a file of kind k, and where its format is described.
const char* taken_by(FileKind k) {
  switch (k) {
    case FileKind::study: return "spinfin study takes it (docs/studies.md)";
    case FileKind::optimization: return "spinfin optimize takes it (docs/optimize.md)";
    case FileKind::scenario: return "spinfin fly takes it (configs/scenarios/README.md); a study names it as its \"base\"";
    case FileKind::vehicle:
      return "spinfin fins --vehicle and spinfin table --vehicle take it (configs/vehicles/README.md); a scenario names "
             "it as its \"vehicle\"";
    case FileKind::unknown: break;
  }
  return "";
}

}  // namespace

FileKind file_kind(const nlohmann::json& doc) {
  if (!doc.is_object()) return FileKind::unknown;
  const auto has = [&](const char* k) { return doc.contains(k); };
  if (has("kind") && has("variables") && has("objective")) return FileKind::optimization;
  if (has("kind") && has("parameters")) return FileKind::study;
  if (!has("kind") && has("initial") && has("aero")) return FileKind::scenario;
  if (!has("kind") && !has("initial") && has("half_angle_deg") && has("fins")) return FileKind::vehicle;
  return FileKind::unknown;
}

void require_file_kind(const nlohmann::json& doc, FileKind expected, const std::string& file) {
  const FileKind got = file_kind(doc);
  if (got == FileKind::unknown || got == expected) return;
  throw SpecError("/", "'" + file + "' is " + what(got) + ", not " + what(expected) + ": " + taken_by(got));
}

}  // namespace spinfin::studies
