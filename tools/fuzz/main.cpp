// spinfin_fuzz: a deterministic mutation fuzzer for the study / vehicle / scenario / optimization
// readers and the one-point commands (issue 11 item 8), seeded from configs/. CI runs a fixed
// budget (tests/CMakeLists.txt); run it longer with a larger --inputs / --commands or another --seed.
#include <CLI/CLI.hpp>

#include <iostream>

#include "tools/fuzz/campaign.hpp"

int main(int argc, char** argv) {
  spinfin::fuzz::CampaignOptions o;
  o.source_dir = SPINFIN_SOURCE_DIR;
  o.executable = SPINFIN_EXE;
  o.work_dir = std::filesystem::temp_directory_path() / "spinfin-fuzz";
  std::string source = o.source_dir.string(), exe = o.executable.string(), work = o.work_dir.string();
  CLI::App app{"Mutation fuzzing of spinfin's input readers and one-point commands"};
  app.add_option("--source", source, "repository whose configs/ seed the mutations")->capture_default_str();
  app.add_option("--exe", exe, "the spinfin executable")->capture_default_str();
  app.add_option("--work", work, "scratch folder (reproducers in WORK/reproducers)")->capture_default_str();
  app.add_option("--seed", o.seed, "generator seed")->capture_default_str();
  app.add_option("--inputs", o.reader_inputs, "mutated files through the readers")->capture_default_str();
  app.add_option("--commands", o.commands, "mutated command lines through spinfin")->capture_default_str();
  app.add_option("--timeout", o.input_timeout_s, "seconds after which one input counts as a hang")
      ->check(CLI::Range(1.0, 3600.0))->capture_default_str();
  app.add_flag("--verbose", o.verbose, "print every input's verdict");
  CLI11_PARSE(app, argc, argv);
  o.source_dir = source;
  o.executable = exe;
  o.work_dir = work;
  try {
    const auto r = spinfin::fuzz::run_campaign(o);
    std::cout << "spinfin_fuzz: seed " << o.seed << ": readers " << r.readers.accepted << " accepted, "
              << r.readers.rejected << " rejected, " << r.readers.failed << " failed; commands "
              << r.commands.accepted << " ok, " << r.commands.rejected << " refused, " << r.commands.failed
              << " failed\n";
    if (r.readers.failed + r.commands.failed > 0) {
      std::cout << "reproducers in " << (o.work_dir / "reproducers").string() << "\n";
      return 1;
    }
    // A campaign whose mutants are all refused (or all read) exercised one path only: the
    // mutator is broken, not the readers sound.
    if (o.reader_inputs >= 100 && (r.readers.accepted == 0 || r.readers.rejected == 0)) {
      std::cout << "spinfin_fuzz: the mutants reached only one outcome of the readers\n";
      return 1;
    }
    if (o.commands >= 50 && (r.commands.accepted == 0 || r.commands.rejected == 0)) {
      std::cout << "spinfin_fuzz: the command lines reached only one outcome\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "spinfin_fuzz: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
