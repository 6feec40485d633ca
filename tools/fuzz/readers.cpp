#include "tools/fuzz/readers.hpp"

#include <stdexcept>

#include "studies/design/design.hpp"
#include "studies/kinds/evaluator.hpp"
#include "studies/optimize/optimization_spec.hpp"
#include "studies/run/runner.hpp"
#include "studies/scenario/flight_scenario.hpp"
#include "studies/scenario/vehicle_json.hpp"
#include "studies/spec/spec.hpp"

namespace spinfin::fuzz {

namespace {

// The kinds whose one evaluation takes milliseconds: their first sample is evaluated too.
bool quick_kind(const std::string& kind) { return kind == "cone" || kind == "shock" || kind == "crossflow"; }

// A row with status ok holds a finite number in every output that must have one (the runner's
// own check; here a breach is a failure, not an input error).
void require_finite_under_ok(const studies::Evaluator& e, const studies::Row& row) {
  if (const auto name = studies::non_finite_output_under_ok(e, row))
    throw std::logic_error("non-finite " + *name + " under status ok");
}

void read_study(const std::filesystem::path& file) {
  const studies::Study study = studies::load_study(file);
  const studies::Design design(study);
  if (design.size() == 0) return;
  for (std::uint64_t i : {std::uint64_t{0}, design.size() - 1}) {
    const nlohmann::json sample = studies::resolve_sample(study, design.sample(i));
    if (!study.evaluator || !quick_kind(study.evaluator->kind())) continue;
    studies::SharedCache cache;
    studies::SampleContext ctx{i, design.stream_seed_of(i), cache};
    require_finite_under_ok(*study.evaluator, study.evaluator->evaluate(sample, ctx));
  }
}

}  // namespace

std::optional<std::function<void(const std::filesystem::path&)>> reader_for(const std::filesystem::path& seed) {
  const std::string folder = seed.parent_path().filename().string();
  if (folder == "studies") return read_study;
  if (folder == "vehicles") return [](const std::filesystem::path& f) { (void)studies::load_vehicle(f.string()); };
  if (folder == "scenarios") return [](const std::filesystem::path& f) { (void)studies::load_flight_scenario(f.string()); };
  if (folder == "optimize") return [](const std::filesystem::path& f) { (void)studies::load_optimization(f); };
  return std::nullopt;
}

}  // namespace spinfin::fuzz
