// The test-only `sleep` kind (enabled by SPINFIN_TEST_EVALUATORS=1): a trivial, slow-on-demand
// evaluator for the scheduler's tests and the BM_StudyOverhead benchmark.
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "studies/kinds/kinds.hpp"

namespace spinfin::studies {

namespace {

class SleepEvaluator final : public Evaluator {
 public:
  std::string kind() const override { return "sleep"; }
  std::vector<InputSpec> inputs() const override {
    return {{"x", "any number", true, {}, true, std::nullopt},
            {"sleep_ms", "time spent per evaluation, ms", false, 0.0, true, std::nullopt},
            {"fail_below", "samples with x below this throw", false, -1e308, true, std::nullopt},
            {"threshold", "x_above is x > threshold", false, 0.0, true, std::nullopt}};
  }
  // x_above: a yes/no outcome, for the nested-design summaries (counts, Wilson intervals).
  std::vector<OutputColumn> outputs() const override {
    return {{"x_squared", "x * x"}, {"x_above", "x > threshold", true}};
  }
  Row evaluate(const nlohmann::json& sample, SampleContext&) const override {
    const double x = number_input(sample, "x");
    const double ms = number_input(sample, "sleep_ms", 0.0);
    if (ms > 0) std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(ms * 1000.0)));
    if (x < number_input(sample, "fail_below", -1e308))
      throw std::runtime_error("x below fail_below, as requested");
    return Row{{x * x, x > number_input(sample, "threshold", 0.0) ? 1.0 : 0.0}, Status::ok, {}};
  }
};

}  // namespace

std::unique_ptr<Evaluator> make_sleep_evaluator() { return std::make_unique<SleepEvaluator>(); }

}  // namespace spinfin::studies
