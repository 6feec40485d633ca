#pragma once
// The validity of each outcome of a flight at the moment it was decided (docs/resonance-metrics.md,
// "Validity per outcome"): an outcome decided at sample k has the status of the flight up to k,
// the most severe row status of rows 0..k (status_severity, the earliest on a tie), `ok` when
// every one of them is ok. An outcome decided at the last sample needed the whole flight and has
// the flight's status (termination and model errors included). `FlightResult::status` stays the
// validity of the whole flight.
#include <vector>

#include "engine/core/status.hpp"
#include "engine/flight/resonance_metrics.hpp"

namespace spinfin::flight {

struct TrajectoryRow;

struct OutcomeValidity {
  Status lock_in = Status::ok;
  Status alpha_divergence = Status::ok;
  Status recovered = Status::ok;
  Status peak_alpha = Status::ok;              // at peak_alpha_sample
  Status lock_in_margin = Status::ok;          // at lock_in_margin_sample
  Status max_fin_normal_force = Status::ok;    // at max_fin_normal_force_sample
};

// `flight_status`: the status of the whole flight (FlightResult::status). `lock_in_failed`: the
// roll balance behind the lock-in score could not be evaluated (the lock-in and its margin are then
// `error` whenever decided).
OutcomeValidity outcome_validity(const std::vector<TrajectoryRow>& rows, const ResonanceSummary& summary,
                                 Status flight_status, bool lock_in_failed = false);

// The status of the flight up to and including row k (k < rows.size()), as above.
Status status_up_to(const std::vector<TrajectoryRow>& rows, std::size_t k, Status flight_status);

}  // namespace spinfin::flight
