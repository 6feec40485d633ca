#pragma once
// Outcome of an engine evaluation. Physics outside a model's range is reported here, never as a
// silent NaN. The short names are the values written to CSV/JSON `status` columns.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace spinfin {

enum class Status : std::uint8_t {
  ok,
  detached,                 // shock angle has no attached solution (deflection beyond maximum)
  subsonic_surface,         // local surface Mach < 1 where a supersonic method is used
  leeward_expansion_limit,  // leeward ray expanded to the documented floor
  no_real_root,             // cross-flow quadratic had no real root
  vacuum_limit,             // Prandtl-Meyer expansion reached the vacuum limit
  not_converged,            // an iterative solver did not meet its tolerance
  outside_table,            // flight condition outside the aerodynamic table's grid; coefficients
                            // clamped to its edge
  error,                    // the evaluation threw; the message is reported beside it
  planform_limit,           // a fin's 3-D linear-theory correction outside its validity (local Mach
                            // below the planform's limit): the correction is held at the limit
};

constexpr std::string_view status_name(Status s) {
  switch (s) {
    case Status::ok: return "ok";
    case Status::detached: return "detached";
    case Status::subsonic_surface: return "subsonic_surface";
    case Status::leeward_expansion_limit: return "leeward_expansion_limit";
    case Status::no_real_root: return "no_real_root";
    case Status::vacuum_limit: return "vacuum_limit";
    case Status::not_converged: return "not_converged";
    case Status::outside_table: return "outside_table";
    case Status::planform_limit: return "planform_limit";
    case Status::error: return "error";
  }
  return "error";
}

// Every status, for reading names back (history files, merged CSVs). A new enumerator goes here too:
// tests/engine/core/test_status.cpp checks that every name round-trips.
inline constexpr std::array all_statuses{Status::ok,           Status::detached,        Status::subsonic_surface,
                                         Status::leeward_expansion_limit, Status::no_real_root,
                                         Status::vacuum_limit, Status::not_converged,   Status::outside_table,
                                         Status::error,        Status::planform_limit};

// The status written as `name`, or none.
constexpr std::optional<Status> status_named(std::string_view name) {
  for (Status s : all_statuses)
    if (status_name(s) == name) return s;
  return std::nullopt;
}

// How far a result is from the model's valid range, for combining statuses: vacuum-limited
// leeward faces and leeward body pressures held at the expansion floor are mild (what they
// replace is below 0.7% of the windward pressure where the shipped flights first meet them:
// docs/resonance-metrics.md, "What each flag does"), a detached shock or a fin planform
// correction held at its limit worse, subsonic local flow (supersonic method invalid) worse
// still, anything else (no root, non-convergence, errors, and a table clamped at its edge: the
// model was not evaluated at that condition at all) worst.
constexpr int status_severity(Status s) {
  switch (s) {
    case Status::ok: return 0;
    case Status::vacuum_limit: return 1;
    case Status::leeward_expansion_limit: return 1;
    case Status::detached: return 2;
    case Status::planform_limit: return 2;
    case Status::subsonic_surface: return 3;
    case Status::outside_table: return 4;
    default: return 4;
  }
}

// The more severe of two statuses (the first on a tie).
constexpr Status worse_status(Status a, Status b) {
  return status_severity(b) > status_severity(a) ? b : a;
}

}  // namespace spinfin
