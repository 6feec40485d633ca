// The test-only `limit_state` kind (enabled by SPINFIN_TEST_EVALUATORS=1): a linear limit state
// of normal loads, whose chance-constrained optimum is known in closed form, so that the chance
// constraints, their certificate and the stratified sampling can be tested end to end against it.
//
//   load = a1 z1 + a2 z2,   failure_margin = capacity - load,   failure = failure_margin < 0.
//
// With z1, z2 independent standard normals, P(failure) = Phi(-capacity / sqrt(a1^2 + a2^2)), and
// the smallest capacity with P(failure) <= eps is sqrt(a1^2 + a2^2) Phi^-1(1 - eps).
#include <chrono>
#include <thread>

#include "studies/kinds/kinds.hpp"

namespace spinfin::studies {

namespace {

class LimitStateEvaluator final : public Evaluator {
 public:
  std::string kind() const override { return "limit_state"; }
  std::vector<InputSpec> inputs() const override {
    return {{"capacity", "the design: resistance of the limit state", true, {}, true, std::nullopt},
            {"z1", "first load variable (a sample-set parameter: standard normal)", false, 0.0, true, std::nullopt},
            {"z2", "second load variable", false, 0.0, true, std::nullopt},
            {"a1", "coefficient of z1", false, 1.0, true, std::nullopt},
            {"a2", "coefficient of z2", false, 1.0, true, std::nullopt},
            {"sleep_ms", "time spent per evaluation, ms (the tests' kill and resume)", false, 0.0, true, std::nullopt}};
  }
  std::vector<OutputColumn> outputs() const override {
    return {{"cost", "the design's cost: its capacity (an objective)"},
            {"load", "a1 z1 + a2 z2"},
            {"failure_margin", "capacity - load"},
            {"failure", "failure_margin < 0", true}};
  }
  Row evaluate(const nlohmann::json& sample, SampleContext&) const override {
    const double ms = number_input(sample, "sleep_ms", 0.0);
    if (ms > 0) std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(ms * 1000.0)));
    const double c = number_input(sample, "capacity");
    const double load = number_input(sample, "a1", 1.0) * number_input(sample, "z1", 0.0) +
                        number_input(sample, "a2", 1.0) * number_input(sample, "z2", 0.0);
    return Row{{c, load, c - load, c - load < 0 ? 1.0 : 0.0}, Status::ok, {}};
  }
};

}  // namespace

std::unique_ptr<Evaluator> make_limit_state_evaluator() { return std::make_unique<LimitStateEvaluator>(); }

}  // namespace spinfin::studies
