#pragma once
// A fuzzing campaign: a fixed number of mutated configs/ files through the readers (in this
// process) and of mutated one-point command lines through the `spinfin` executable, each judged
// by verdict.hpp. Deterministic for a seed; every failure is saved as a reproducer.
#include <cstdint>
#include <filesystem>
#include <string>

namespace spinfin::fuzz {

struct CampaignOptions {
  std::filesystem::path source_dir;  // the repository (configs/ are the seeds)
  std::filesystem::path executable;  // spinfin
  std::filesystem::path work_dir;    // scratch; reproducers go to work_dir/reproducers
  std::uint64_t seed = 1;
  std::uint64_t reader_inputs = 2000;
  std::uint64_t commands = 200;
  double input_timeout_s = 20;  // one input longer than this is a hang
  bool verbose = false;
};

struct Tally {
  std::uint64_t accepted = 0, rejected = 0, failed = 0;
};

struct CampaignResult {
  Tally readers, commands;
};

CampaignResult run_campaign(const CampaignOptions& o);

}  // namespace spinfin::fuzz
