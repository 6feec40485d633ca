// The evaluation kinds a study can name (test-only kinds listed when SPINFIN_TEST_EVALUATORS=1).
#include <cstdlib>
#include <cstring>

#include "studies/kinds/kinds.hpp"

namespace spinfin::studies {

std::vector<KindInfo> evaluation_kinds() {
  std::vector<KindInfo> kinds = {
      {"crossflow", "body surface pressure, Mach and cross-flow angle round a sphere-cone at incidence", make_crossflow_evaluator, false},
      {"fins", "fin-set roll coefficients (eq. 2), moments and peak fin load of a vehicle", make_fins_evaluator, false},
      {"trajectory", "6-DOF trajectory of a flight scenario: peak alpha, resonance, lock-in", make_trajectory_evaluator, false},
      {"cone", "Taylor-Maccoll sharp-cone flow at zero incidence", make_cone_evaluator, false},
      {"shock", "weak oblique shock on a wedge", make_shock_evaluator, false},
      {"ishigami", "Ishigami function, the analytic check of Sobol indices (docs/sensitivity.md)", make_ishigami_evaluator, false},
      {"sobol_g", "Sobol' g-function of 8 inputs, the analytic check of Sobol indices", make_sobol_g_evaluator, false},
      {"sleep", "test-only trivial evaluator", make_sleep_evaluator, true},
      {"rosenbrock", "test-only analytic problem of the optimizer tests", make_rosenbrock_evaluator, true},
      {"limit_state", "test-only linear limit state of normal loads (chance constraints)", make_limit_state_evaluator, true},
  };
  const char* test = std::getenv("SPINFIN_TEST_EVALUATORS");
  const bool with_test = test != nullptr && std::strcmp(test, "1") == 0;
  std::vector<KindInfo> listed;
  for (auto& k : kinds)
    if (!k.test_only || with_test) listed.push_back(std::move(k));
  return listed;
}

std::vector<std::string> evaluation_kind_names() {
  std::vector<std::string> names;
  for (const auto& k : evaluation_kinds()) names.push_back(k.name);
  return names;
}

std::optional<KindInfo> find_kind(const std::string& name) {
  for (auto& k : evaluation_kinds())
    if (k.name == name) return k;
  return std::nullopt;
}

}  // namespace spinfin::studies
