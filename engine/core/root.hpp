#pragma once
// One bracketed root search for every solver (shock angle, cone shock angle, Prandtl-Meyer
// inverse, the V_theta = 0 ray, flight events): Boost's TOMS 748 with an iteration cap, where a
// bracket that does not hold (ends out of order, not finite or of one sign) or a search that
// runs out of iterations is reported to the caller, which turns it into a status
// (not_converged), never a library exception text ("do not bracket the root") or a hang.
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <boost/math/tools/roots.hpp>

namespace spinfin {

struct Root {
  double x = std::numeric_limits<double>::quiet_NaN();  // the midpoint of the final bracket
  bool converged = false;  // false: no valid bracket, or the iteration cap was reached
};

// Root of f in [lo, hi] given f(lo) = f_lo and f(hi) = f_hi of opposite signs (or one zero),
// to `bits` binary digits in at most max_iterations evaluations.
template <class F>
Root bracketed_root(F&& f, double lo, double hi, double f_lo, double f_hi, int bits,
                    std::uintmax_t max_iterations) {
  if (!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi) || !std::isfinite(f_lo) || !std::isfinite(f_hi) ||
      ((f_lo > 0.0) == (f_hi > 0.0) && f_lo != 0.0 && f_hi != 0.0))
    return {};
  if (f_lo == 0.0) return {lo, true};
  if (f_hi == 0.0) return {hi, true};
  std::uintmax_t iterations = max_iterations;
  try {
    const auto [a, b] = boost::math::tools::toms748_solve(f, lo, hi, f_lo, f_hi,
                                                          boost::math::tools::eps_tolerance<double>(bits), iterations);
    return {0.5 * (a + b), iterations < max_iterations};
  } catch (const std::domain_error&) {  // a NaN inside the bracket broke TOMS 748's assumptions
    return {};
  } catch (const boost::math::evaluation_error&) {
    return {};
  }
}

template <class F>
Root bracketed_root(F&& f, double lo, double hi, int bits, std::uintmax_t max_iterations) {
  return bracketed_root(f, lo, hi, f(lo), f(hi), bits, max_iterations);
}

}  // namespace spinfin
