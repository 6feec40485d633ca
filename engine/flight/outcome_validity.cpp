#include "engine/flight/outcome_validity.hpp"

#include "engine/flight/trajectory.hpp"

namespace spinfin::flight {

Status status_up_to(const std::vector<TrajectoryRow>& rows, std::size_t k, Status flight_status) {
  if (rows.empty() || k + 1 >= rows.size()) return flight_status;
  Status worst = Status::ok;
  for (std::size_t i = 0; i <= k; ++i) worst = worse_status(worst, rows[i].status);
  return worst;
}

OutcomeValidity outcome_validity(const std::vector<TrajectoryRow>& rows, const ResonanceSummary& s,
                                 Status flight_status, bool lock_in_failed) {
  const auto at = [&](std::size_t k) { return status_up_to(rows, k, flight_status); };
  OutcomeValidity v;
  v.lock_in = lock_in_failed ? Status::error : at(s.lock_in_decided.sample);
  v.alpha_divergence = at(s.alpha_divergence_decided.sample);
  v.recovered = at(s.recovered_decided.sample);
  v.peak_alpha = at(s.peak_alpha_sample);
  v.lock_in_margin = lock_in_failed ? Status::error : at(s.lock_in_margin_sample);
  v.max_fin_normal_force = at(s.max_fin_normal_force_sample);
  return v;
}

}  // namespace spinfin::flight
