#pragma once
// Factories of the evaluation kinds, one source file each (<kind>_kind.cpp), listed by the
// registry (registry.cpp). Inputs, outputs and statuses of each kind: docs/studies.md.
#include <memory>

#include "studies/kinds/evaluator.hpp"

namespace spinfin::studies {

std::unique_ptr<Evaluator> make_cone_evaluator();        // cone_kind.cpp
std::unique_ptr<Evaluator> make_shock_evaluator();       // shock_kind.cpp
std::unique_ptr<Evaluator> make_crossflow_evaluator();   // crossflow_kind.cpp
std::unique_ptr<Evaluator> make_fins_evaluator();        // fins_kind.cpp
std::unique_ptr<Evaluator> make_trajectory_evaluator();  // trajectory_kind.cpp
// Analytic test functions of sensitivity analysis (sensitivity_test_kinds.cpp): `ishigami`
// (inputs x1, x2, x3, a = 7, b = 0.1; output y) and `sobol_g` (x1 ... x8, a1 ... a8; output y).
std::unique_ptr<Evaluator> make_ishigami_evaluator();
std::unique_ptr<Evaluator> make_sobol_g_evaluator();
// Test-only kind `sleep`: inputs x, sleep_ms (default 0), fail_below (default -inf); outputs
// x_squared. Sleeps, then throws when x < fail_below, so tests can exercise timing, kills and
// error capture without physics.
std::unique_ptr<Evaluator> make_sleep_evaluator();       // sleep_kind.cpp
// Test-only kind `rosenbrock`: inputs x, y, shift (0), fail_above_x, sleep_ms; outputs
// rosenbrock, disk (x^2 + y^2), line (x + y) of (x + shift, y + shift): the optimizer's
// analytic problem through the study machinery.
std::unique_ptr<Evaluator> make_rosenbrock_evaluator();  // rosenbrock_kind.cpp
// Test-only kind `limit_state`: inputs capacity, z1, z2 (0), a1, a2 (1), sleep_ms (0); outputs cost (= capacity), load
// (a1 z1 + a2 z2), failure_margin (capacity - load), failure (margin < 0): a chance constraint
// with a closed-form optimum.
std::unique_ptr<Evaluator> make_limit_state_evaluator();  // limit_state_kind.cpp

}  // namespace spinfin::studies
