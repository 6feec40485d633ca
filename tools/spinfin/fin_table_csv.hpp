#pragma once
// `spinfin table --csv FILE`: every node of a fin table as one CSV row, to plot or check it
// elsewhere. Columns (units in the names, angles in degrees at this edge): mach, alpha_deg,
// cant_deg (control cant of the movable fins), roll_deg (vehicle roll from the windward ray),
// then the node's FinSetLoads coefficients on q S (forces) and q S d (moments), non-rolling axes
// (engine/fins/fin_loads.hpp): cl_roll, ca_axial, cn_normal, cy_side, cm_pitch, cn_yaw,
// cn_peak_fin (max over fins of one fin's |CN|), clp_per_rad, cmq_per_rad, and status.
#include <string>
#include <vector>

#include "engine/fins/aero_table.hpp"

namespace spinfin::cli {

const std::vector<std::string>& fin_table_csv_columns();
// The whole file: header, then rows in the table's order (Mach, alpha, cant, roll; roll fastest).
std::string fin_table_csv(const fins::AeroTable& table);
// True when `path` starts like a file fin_table_csv wrote (its first columns: mach, alpha_deg,
// cant_deg, roll_deg; an older spinfin's has fewer columns after them): `table --csv` replaces
// such a file, and refuses any other unless --force.
bool is_fin_table_csv(const std::string& path);

}  // namespace spinfin::cli
