#pragma once
// The study of an output folder, read back from DIR/study.json: its resolved study ("study") is
// parsed again (it is self-contained: files inlined, ranges expanded, defaults filled in) and
// must give the recorded study_hash, so what is rebuilt is exactly what ran. Used by `merge` (to
// summarise a nested study) and `spinfin sample` (to resolve one sample again).
#include <filesystem>

#include <nlohmann/json.hpp>

#include "studies/spec/spec.hpp"

namespace spinfin::studies {

// Throws OutputDirError naming DIR/study.json when it is missing, unreadable, or its study no
// longer parses to the recorded hash (written by another spinfin version).
Study study_of_record(const nlohmann::json& record, const std::filesystem::path& where);
Study load_output_study(const std::filesystem::path& dir);

}  // namespace spinfin::studies
