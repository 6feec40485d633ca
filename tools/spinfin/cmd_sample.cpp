// `spinfin sample DIR --index I --out OUT`: one sample of a study again, e.g. the worst case of
// a Monte Carlo (summary.csv's worst_sample). The study is read back from DIR/study.json (its
// resolved study must give the recorded hash, studies/output/study_record.hpp), sample I is
// drawn as the run drew it (design.hpp: from I alone) and resolved onto the base:
// OUT/sample.json is that document. For a trajectory study it is a complete scenario (vehicle
// inlined), flown as `spinfin fly OUT/sample.json` would: OUT/trajectory.csv, OUT/summary.json.
// Bad DIR or --index: one line, exit 2, nothing written. A non-empty OUT that holds another
// sample (its sample.json is another document) or no sample at all is refused unless --force,
// as `fly` refuses another scenario's folder.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "engine/core/atomic_file.hpp"
#include "studies/design/design.hpp"
#include "studies/output/output_error.hpp"
#include "studies/output/output_lock.hpp"
#include "studies/output/study_record.hpp"
#include "studies/scenario/flight_output.hpp"
#include "studies/scenario/scenario_flight.hpp"
#include "studies/spec/json_file.hpp"
#include "tools/spinfin/cli_common.hpp"
#include "tools/spinfin/cli_options.hpp"

namespace spinfin::cli {

namespace {

struct SampleOptions {
  std::string dir;
  std::uint64_t index = 0;
  std::string out_dir;
  bool force = false;
};

inline constexpr const char* kSampleFile = "sample.json";

// OUT is missing, empty (lock and temporary files aside) or holds this very sample document.
void require_sample_folder(const std::filesystem::path& out, const nlohmann::json& document) {
  if (studies::holds_no_results(out)) return;
  const std::string d = out.string();
  if (!std::filesystem::is_directory(out)) throw studies::OutputDirError("--out " + d + " exists and is not a folder");
  nlohmann::json old;
  try {
    old = studies::read_json_file((out / kSampleFile).string(), "");
  } catch (const std::exception&) {
    throw studies::OutputDirError("--out " + d + " is not empty and holds no spinfin sample (no readable " +
                                  std::string(kSampleFile) + "); choose another --out folder, or pass --force to write into it");
  }
  if (old != document)
    throw studies::OutputDirError("--out " + d + " holds another sample (its " + std::string(kSampleFile) +
                                  " is another document); choose another --out folder, or pass --force to overwrite it");
}

}  // namespace

void register_sample(CLI::App& app) {
  auto o = std::make_shared<SampleOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sample", "one sample of a study folder again (e.g. its worst or most likely lock-in draw): the resolved "
                "document, flown when it is a flight");
  as_dir(cmd->add_option("DIR", o->dir, "study output folder (holds study.json)"))->required();
  cmd->add_option("--index", o->index, "the sample's index (results.csv `sample`, summary.csv `worst_sample`)")->required();
  as_dir(cmd->add_option("--out", o->out_dir, "output folder (created if missing)"))->required();
  cmd->add_flag("--force", o->force, "overwrite an --out folder that holds another sample (or other files)");
  cmd->callback([o] {
    const studies::Study study = studies::load_output_study(o->dir);
    const studies::Design design(study);
    if (o->index >= design.size())
      throw std::invalid_argument("--index: value " + std::to_string(o->index) + " is outside the allowed range [0, " +
                                  std::to_string(design.size() - 1) + "]: the study in " + o->dir + " has " +
                                  std::to_string(design.size()) + " samples");
    const std::vector<nlohmann::json> values = design.sample(o->index);
    const nlohmann::json document = studies::resolve_sample(study, values);
    const bool flies = study.kind == "trajectory";
    // A sample whose document the scenario parser refuses (e.g. a fins[3] path on two fins) is
    // an error row in the study; here it is said before anything is written.
    std::optional<studies::FlightScenario> scenario;
    if (flies) scenario = studies::parse_flight_scenario(document);

    const std::filesystem::path out(o->out_dir);
    const studies::OutputLock lock = studies::OutputLock::folder(out);
    if (!o->force) require_sample_folder(out, document);
    AtomicFile file(out / kSampleFile);
    file.write(document.dump(2) + "\n");
    file.commit();

    nlohmann::ordered_json report = {{"sample", o->index}};
    if (design.nested()) {
      const auto [outer, inner] = design.split(o->index);
      report["outer_sample"] = outer, report["inner_sample"] = inner;
    }
    report["parameters"] = nlohmann::ordered_json::object();
    const auto params = study.sample_parameters();
    for (std::size_t k = 0; k < params.size(); ++k) report["parameters"][params[k]->column] = nlohmann::ordered_json::parse(values[k].dump());
    report["document"] = (out / kSampleFile).string();
    if (flies) {
      std::fprintf(stderr, "spinfin sample: flying sample %llu of %s\n", static_cast<unsigned long long>(o->index), o->dir.c_str());
      const flight::FlightResult r = studies::fly_scenario(*scenario);
      studies::write_flight_outputs(out, r, *scenario);
      report["summary"] = studies::flight_summary_json(r, *scenario);
    }
    print_json(report);
  });
}

}  // namespace spinfin::cli
