#pragma once
// The readers a configs/ file goes through, chosen by its folder, as far as the commands take it
// before any long computation: a study is parsed, its design built and its first and last samples
// resolved (and evaluated, for the millisecond kinds cone, shock and crossflow: a row with
// status ok must hold finite numbers); a vehicle, scenario or optimization file is parsed into
// its engine structs.
#include <filesystem>
#include <functional>
#include <optional>

namespace spinfin::fuzz {

// The reading of files like `seed` (configs/studies/x.json -> the study reader, ...); none for a
// folder spinfin does not read.
std::optional<std::function<void(const std::filesystem::path&)>> reader_for(const std::filesystem::path& seed);

}  // namespace spinfin::fuzz
