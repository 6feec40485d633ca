// Two analytic test functions of global sensitivity analysis, as study kinds, so that the
// `sobol` design and sensitivity.csv are checked against closed-form Sobol indices through the
// same machinery as a trajectory study (tests/studies/aggregate/test_sobol_indices_cli.cpp):
//
//   ishigami: y = sin x1 + a sin^2 x2 + b x3^4 sin x1 (Ishigami & Homma 1990), inputs x1, x2, x3
//     (uniform on [-pi, pi] in the usual setting), a (7), b (0.1);
//   sobol_g:  y = prod_i (|4 x_i - 2| + a_i) / (1 + a_i) over i = 1..8 (Saltelli & Sobol' 1995),
//     inputs x1 ... x8 (uniform on [0, 1]) and a1 ... a8 (default 0, 1, 4.5, 9, 99, 99, 99, 99,
//     the coefficients of Saltelli et al. 2010, Comput. Phys. Commun. 181, 259-270).
// Their analytic indices: docs/sensitivity.md.
#include <array>
#include <cmath>
#include <string>

#include "studies/kinds/kinds.hpp"

namespace spinfin::studies {

namespace {

class IshigamiEvaluator final : public Evaluator {
 public:
  std::string kind() const override { return "ishigami"; }
  std::vector<InputSpec> inputs() const override {
    return {{"x1", "first input (uniform on [-pi, pi] in the usual setting)", true, {}, true, std::nullopt},
            {"x2", "second input", true, {}, true, std::nullopt},
            {"x3", "third input", true, {}, true, std::nullopt},
            {"a", "coefficient of sin^2 x2", false, 7.0, true, std::nullopt},
            {"b", "coefficient of x3^4 sin x1", false, 0.1, true, std::nullopt}};
  }
  std::vector<OutputColumn> outputs() const override {
    return {{"y", "sin x1 + a sin^2 x2 + b x3^4 sin x1"}};
  }
  Row evaluate(const nlohmann::json& sample, SampleContext&) const override {
    const double x1 = number_input(sample, "x1"), x2 = number_input(sample, "x2"), x3 = number_input(sample, "x3");
    const double a = number_input(sample, "a", 7.0), b = number_input(sample, "b", 0.1);
    const double s2 = std::sin(x2);
    return Row{{std::sin(x1) + a * s2 * s2 + b * std::pow(x3, 4) * std::sin(x1)}, Status::ok, {}};
  }
};

constexpr std::array<double, 8> kSobolGDefaults{0.0, 1.0, 4.5, 9.0, 99.0, 99.0, 99.0, 99.0};

// "x3", "a3" (appended, not `"x" + std::to_string(i)`: GCC 12's -Wrestrict misreads that).
std::string indexed(const char* prefix, int i) {
  std::string name = prefix;
  name += std::to_string(i);
  return name;
}

class SobolGEvaluator final : public Evaluator {
 public:
  std::string kind() const override { return "sobol_g"; }
  std::vector<InputSpec> inputs() const override {
    std::vector<InputSpec> in;
    for (int i = 1; i <= 8; ++i)
      in.push_back({indexed("x", i), "input (uniform on [0, 1])", true, {}, true, std::nullopt});
    for (int i = 1; i <= 8; ++i)
      in.push_back({indexed("a", i), "coefficient of the input of the same number (>= 0; large: unimportant)", false,
                    kSobolGDefaults[static_cast<std::size_t>(i - 1)], true, std::nullopt});
    return in;
  }
  std::vector<OutputColumn> outputs() const override {
    return {{"y", "prod_i (|4 x_i - 2| + a_i) / (1 + a_i)"}};
  }
  Row evaluate(const nlohmann::json& sample, SampleContext&) const override {
    double y = 1.0;
    for (int i = 1; i <= 8; ++i) {
      const double x = number_input(sample, indexed("x", i));
      const double a = number_input(sample, indexed("a", i), kSobolGDefaults[static_cast<std::size_t>(i - 1)]);
      y *= (std::abs(4.0 * x - 2.0) + a) / (1.0 + a);
    }
    return Row{{y}, Status::ok, {}};
  }
};

}  // namespace

std::unique_ptr<Evaluator> make_ishigami_evaluator() { return std::make_unique<IshigamiEvaluator>(); }
std::unique_ptr<Evaluator> make_sobol_g_evaluator() { return std::make_unique<SobolGEvaluator>(); }

}  // namespace spinfin::studies
