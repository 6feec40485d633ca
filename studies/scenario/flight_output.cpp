#include "studies/scenario/flight_output.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <numbers>
#include <exception>
#include <utility>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <oneapi/tbb/flow_graph.h>

#include "engine/core/atomic_file.hpp"
#include "engine/core/units.hpp"
#include "studies/output/g10_number.hpp"
#include "spinfin/version.hpp"
#include "studies/output/output_error.hpp"
#include "studies/output/output_lock.hpp"
#include "studies/scenario/unusual_inputs.hpp"
#include "studies/spec/hash.hpp"
#include "studies/spec/json_file.hpp"

namespace spinfin::studies {

namespace {
nlohmann::ordered_json finite_or_null(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json();
}
}  // namespace

namespace {
// The most one row can take: 30 numbers, the status, 30 commas and the newline.
constexpr std::size_t kMaxRowChars = 30 * (kG10MaxChars + 1) + 64 + 2;

// One row's cells (see the header in trajectory_csv), ending in '\n', written at `p` (room for
// kMaxRowChars); returns their end. Straight into the caller's buffer: appending each number to
// a string (a capacity check and a copy per cell) was a third of the formatting.
char* write_trajectory_row(char* p, const flight::TrajectoryRow& w) {
  auto cell = [&p](double x) {
    p = write_g10(p, x);
    *p++ = ',';
  };
  auto text = [&p](std::string_view t) {
    p = std::copy(t.begin(), t.end(), p);
  };
  cell(w.time_s);
  cell(w.altitude_m);
  cell(w.downrange_m);
  cell(w.speed_m_s);
  cell(rad_to_deg(w.flight_path_angle));
  cell(w.mach);
  cell(w.dynamic_pressure_Pa);
  cell(rad_to_deg(w.alpha_total));
  cell(rad_to_deg(w.roll_orientation));
  cell(rad_to_deg(w.body_rates.x()));
  cell(rad_to_deg(w.body_rates.y()));
  cell(rad_to_deg(w.body_rates.z()));
  cell(w.body_rates.x() / (2.0 * std::numbers::pi));
  cell(w.omega_n);
  cell(w.critical_spin);
  cell(w.spin_over_omega_n);
  cell(w.spin_over_critical);
  cell(rad_to_deg(w.cant));
  cell(rad_to_deg(w.cant_command));
  cell(w.spin_command / (2.0 * std::numbers::pi));
  cell(w.fin_roll_coefficient);
  cell(w.fin_normal_force_N);
  text(status_name(w.status));
  *p++ = ',';
  // omega_n in Hz, beside the spin in Hz (the same quantity as omega_n_rad_s, another unit).
  cell(w.omega_n / (2.0 * std::numbers::pi));
  cell(w.reynolds_per_m);
  if (w.entropy_swallowed_fraction) p = write_g10(p, *w.entropy_swallowed_fraction);  // empty: linear aerodynamics
  *p++ = ',';
  cell(w.roll_damping);
  cell(w.pitch_damping);
  // The roll equation at p_crit, evaluated in the resonance band only (empty elsewhere).
  if (w.roll_balance.evaluated) {
    cell(w.roll_balance.drive);
    cell(w.roll_balance.hold_low);
    p = write_g10(p, w.roll_balance.hold_high);
  } else {
    text(",,");
  }
  *p++ = '\n';
  return p;
}

constexpr std::string_view kTrajectoryHeader =
    "time_s,altitude_m,downrange_m,speed_m_s,flight_path_angle_deg,mach,"
    "dynamic_pressure_Pa,alpha_total_deg,roll_orientation_deg,p_deg_s,q_deg_s,r_deg_s,"
    "spin_hz,omega_n_rad_s,critical_spin_rad_s,p_over_omega_n,p_over_p_crit,cant_deg,"
    "cant_command_deg,spin_command_hz,fin_roll_coefficient,fin_normal_force_N,status,"
    "pitch_frequency_hz,reynolds_per_m,"
    "entropy_swallowed_fraction,clp_per_rad,cmq_per_rad,roll_drive_at_critical_rad_s2,roll_hold_min_rad_s2,"
    "roll_hold_max_rad_s2\n";
// write_trajectory_row's room (kMaxRowChars) is for 31 columns: 30 numbers and the status.
static_assert(std::ranges::count(kTrajectoryHeader, ',') == 30, "a column more needs kMaxRowChars and the row writer");

// Rows formatted as one piece of trajectory.csv, in the buffer they were written into (room for
// the longest rows; not copied into a string of their length).
struct RowsText {
  std::unique_ptr<char[]> data;
  std::size_t size = 0;
  std::string_view view() const { return {data.get(), size}; }
};
RowsText rows_text(std::span<const flight::TrajectoryRow> rows) {
  RowsText text{std::make_unique_for_overwrite<char[]>(rows.size() * kMaxRowChars)};
  char* p = text.data.get();
  for (const flight::TrajectoryRow& w : rows) p = write_trajectory_row(p, w);
  text.size = static_cast<std::size_t>(p - text.data.get());
  return text;
}

constexpr std::size_t kBlockRows = 192;  // rows per piece: ~64 KB of text
}  // namespace

std::string trajectory_csv(const flight::FlightResult& r) {
  std::string out(kTrajectoryHeader);
  const std::span<const flight::TrajectoryRow> rows(r.rows);
  for (std::size_t k = 0; k < rows.size(); k += kBlockRows)
    out += rows_text(rows.subspan(k, std::min(kBlockRows, rows.size() - k))).view();
  return out;
}

void write_trajectory_csv(std::ostream& out, const flight::FlightResult& r) { out << trajectory_csv(r); }

namespace {
// One damping derivative: the scenario's value (null when a model supplies it), where it came
// from, and the range the applied value took over the rows.
void add_damping(nlohmann::ordered_json& j, const std::string& name, const std::optional<double>& typed,
                 const char* source, const char* range_key, const flight::FlightResult& r,
                 double flight::TrajectoryRow::*field) {
  j[name + "_per_rad"] = typed ? nlohmann::ordered_json(*typed) : nlohmann::ordered_json();
  j[name + "_source"] = source;
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const flight::TrajectoryRow& w : r.rows) {
    lo = std::min(lo, w.*field);
    hi = std::max(hi, w.*field);
  }
  j[range_key] = r.rows.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json::array({lo, hi});
}
}  // namespace

nlohmann::ordered_json damping_summary_json(const FlightScenario& s, const flight::FlightResult& r) {
  nlohmann::ordered_json j;
  if (s.aero_model != "tables") {  // the linear model's inputs (0 when not given)
    const flight::DampingDerivatives& d = s.aero.damping;
    add_damping(j, "roll_damping", d.roll.value_or(0.0), "linear_input", "clp_per_rad_range", r,
                &flight::TrajectoryRow::roll_damping);
    add_damping(j, "pitch_damping", d.pitch.value_or(0.0), "linear_input", "cmq_per_rad_range", r,
                &flight::TrajectoryRow::pitch_damping);
    return j;
  }
  const flight::DampingDerivatives& d = s.tables.damping;
  add_damping(j, "roll_damping", d.roll, d.roll ? "override" : "fin_table", "clp_per_rad_range", r,
              &flight::TrajectoryRow::roll_damping);
  add_damping(j, "pitch_damping", d.pitch, d.pitch ? "override" : "body_and_fin_tables", "cmq_per_rad_range", r,
              &flight::TrajectoryRow::pitch_damping);
  return j;
}

nlohmann::ordered_json flight_summary_json(const flight::FlightResult& r) {
  const flight::ResonanceSummary& s = r.summary;
  nlohmann::ordered_json j;
  j["peak_alpha_deg"] = finite_or_null(rad_to_deg(s.peak_alpha));
  j["time_in_resonance_s"] = finite_or_null(s.time_in_resonance_s);
  // Each outcome with the time it was decided and the validity of the flight up to then
  // (docs/resonance-metrics.md, "Validity per outcome"); `status` below is the whole flight's.
  const flight::OutcomeValidity& v = r.validity;
  j["peak_alpha_status"] = status_name(v.peak_alpha);
  j["lock_in"] = s.lock_in;
  j["lock_in_time_s"] = finite_or_null(s.lock_in_decided.time_s);
  j["lock_in_status"] = status_name(v.lock_in);
  j["alpha_divergence"] = s.alpha_divergence;
  j["alpha_divergence_time_s"] = finite_or_null(s.alpha_divergence_decided.time_s);
  j["alpha_divergence_status"] = status_name(v.alpha_divergence);
  j["recovered"] = s.recovered;
  j["recovered_time_s"] = finite_or_null(s.recovered_decided.time_s);
  j["recovered_status"] = status_name(v.recovered);
  j["lock_in_margin"] = finite_or_null(s.lock_in_margin);
  j["lock_in_margin_time_s"] = finite_or_null(s.lock_in_margin_time_s);
  j["lock_in_margin_status"] = status_name(v.lock_in_margin);
  j["final_spin_hz"] = finite_or_null(s.final_spin_hz);
  j["max_fin_normal_force_N"] = finite_or_null(s.max_fin_normal_force_N);
  j["max_fin_normal_force_time_s"] = finite_or_null(s.max_fin_normal_force_time_s);
  j["max_fin_normal_force_status"] = status_name(v.max_fin_normal_force);
  j["status"] = status_name(r.status);
  j["termination"] = flight::termination_name(r.termination);
  j["final_time_s"] = finite_or_null(r.final_time_s);
  j["peak_alpha_time_s"] = finite_or_null(s.peak_alpha_time_s);
  j["longest_resonance_cycles"] = finite_or_null(s.longest_resonance_cycles);
  j["steps"] = r.steps;
  j["rhs_evaluations"] = r.rhs_evaluations;
  if (!r.message.empty()) j["message"] = r.message;
  return j;
}

nlohmann::ordered_json flight_summary_json(const flight::FlightResult& r, const FlightScenario& s) {
  nlohmann::ordered_json j = flight_summary_json(r);
  j["damping"] = damping_summary_json(s, r);
  if (const auto w = unusual_scenario_inputs(s); !w.empty()) j["warnings"] = w;  // legal but unusual values
  j["scenario_hash"] = hash_text(s.hash);
  j["spinfin_version"] = kVersion;
  return j;
}

void require_flight_folder(const std::filesystem::path& dir, const FlightScenario& s) {
  if (holds_no_results(dir)) return;
  const std::string d = dir.string();
  if (!std::filesystem::is_directory(dir)) throw OutputDirError("--out " + d + " exists and is not a folder");
  std::string old;
  try {
    old = read_json_file(dir / "summary.json", "").value("scenario_hash", "");
  } catch (const std::exception&) {
    throw OutputDirError("--out " + d + " is not empty and holds no spinfin flight (no readable summary.json); choose "
                         "another --out folder, or pass --force to write into it");
  }
  if (old != hash_text(s.hash))
    throw OutputDirError("--out " + d + " holds the flight of another scenario (" + (old.empty() ? "unrecorded" : old) +
                         ", this scenario is " + hash_text(s.hash) + "); choose another --out folder, or pass --force "
                         "to overwrite it");
}

// trajectory.csv in pieces of kBlockRows rows: each piece formatted by a task of the caller's
// arena as soon as its rows are in (in parallel with the flight and with each other), then put
// in order (sequencer_node) and written by one serial node, so the bytes are those of
// trajectory_csv whatever the thread count.
struct FlightOutputStream::Impl {
  struct Piece {
    std::size_t index = 0;
    std::vector<flight::TrajectoryRow> rows;
    RowsText text;
    bool last = false;  // after it, the writer flushes the file to disk (fsync) at once
  };
  using Message = std::shared_ptr<Piece>;

  explicit Impl(const std::filesystem::path& folder)
      : dir(folder), csv(folder / "trajectory.csv"),
        format(graph, tbb::flow::unlimited,
               [](Message m) {
                 m->text = rows_text(m->rows);
                 m->rows = {};
                 return m;
               }),
        order(graph, [](const Message& m) { return m->index; }),
        write(graph, tbb::flow::serial, [this](const Message& m) {
          if (!error) {
            try {
              csv.write(m->text.view());
              if (m->last) csv.finish();  // while finish() builds and writes summary.json
            } catch (...) {
              error = std::current_exception();
            }
          }
          return tbb::flow::continue_msg();
        }) {
    tbb::flow::make_edge(format, order);
    tbb::flow::make_edge(order, write);
    filling->rows.reserve(kBlockRows);
    csv.write(kTrajectoryHeader);
  }
  ~Impl() {
    try {
      graph.wait_for_all();  // no task may outlive the nodes
    } catch (...) {
    }
  }
  // The piece being filled goes to the formatter (the last one: perhaps empty, then the fsync);
  // its successor is made first, so a failed allocation leaves a piece to fill.
  void send(bool last = false) {
    Message next = std::make_shared<Piece>();
    next->rows.reserve(kBlockRows);
    const Message full = std::exchange(filling, std::move(next));
    full->index = pieces++;
    full->last = last;
    format.try_put(full);
  }

  std::filesystem::path dir;
  AtomicFile csv;
  tbb::flow::graph graph;
  tbb::flow::function_node<Message, Message> format;
  tbb::flow::sequencer_node<Message> order;
  tbb::flow::function_node<Message, tbb::flow::continue_msg> write;
  Message filling = std::make_shared<Piece>();  // rows not yet sent, copied once
  std::size_t pieces = 0;
  // The first failure, reported by finish(): of the writer node (a full disk) and of add() on
  // the flight's thread (an allocation), each written by one thread only.
  std::exception_ptr error, add_error;
};

FlightOutputStream::FlightOutputStream(const std::filesystem::path& dir) : impl_(std::make_unique<Impl>(dir)) {}

FlightOutputStream::~FlightOutputStream() = default;

void FlightOutputStream::add(std::span<const flight::TrajectoryRow> rows) noexcept {
  try {
    while (!rows.empty()) {
      std::vector<flight::TrajectoryRow>& piece = impl_->filling->rows;
      const std::size_t take = std::min(rows.size(), kBlockRows - piece.size());
      piece.insert(piece.end(), rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(take));
      rows = rows.subspan(take);
      if (piece.size() == kBlockRows) impl_->send();
    }
  } catch (...) {
    if (!impl_->add_error) impl_->add_error = std::current_exception();
  }
}

nlohmann::ordered_json FlightOutputStream::finish(const flight::FlightResult& r, const FlightScenario& s) {
  if (impl_->add_error) std::rethrow_exception(impl_->add_error);
  impl_->send(true);  // the rest (perhaps no row), then trajectory.csv's fsync
  // Both files staged before either replaces its target (write_files_atomically's order).
  nlohmann::ordered_json summary_json = flight_summary_json(r, s);
  AtomicFile summary(impl_->dir / "summary.json");
  summary.write(summary_json.dump(2) + "\n");
  summary.finish();
  impl_->graph.wait_for_all();
  if (impl_->error) std::rethrow_exception(impl_->error);
  impl_->csv.commit();
  summary.commit();
  return summary_json;
}

void write_flight_outputs(const std::filesystem::path& dir, const flight::FlightResult& r, const FlightScenario& s) {
  FlightOutputStream out(dir);
  out.add(r.rows);
  out.finish(r, s);
}

}  // namespace spinfin::studies
