#include "tools/spinfin/fin_table_csv.hpp"

#include <fstream>

#include "engine/core/status.hpp"
#include "engine/core/units.hpp"
#include "studies/output/csv.hpp"

namespace spinfin::cli {

const std::vector<std::string>& fin_table_csv_columns() {
  static const std::vector<std::string> columns{"mach",     "alpha_deg", "cant_deg",    "roll_deg",    "cl_roll",
                                                "ca_axial", "cn_normal", "cy_side",     "cm_pitch",    "cn_yaw",
                                                "cn_peak_fin", "clp_per_rad", "cmq_per_rad", "cy_p_per_rad",
                                                "cn_p_per_rad", "cn_normal_p_per_rad", "cm_p_per_rad", "status"};
  return columns;
}

std::string fin_table_csv(const fins::AeroTable& table) {
  const fins::TableGrid& g = table.grid();
  std::string out = studies::csv_header(fin_table_csv_columns());
  const auto cell = [&out](double x) {
    studies::append_number(out, x);
    out += ',';
  };
  for (int im = 0; im < static_cast<int>(g.mach.size()); ++im)
    for (int ia = 0; ia < static_cast<int>(g.alpha.size()); ++ia)
      for (int ic = 0; ic < static_cast<int>(g.cant.size()); ++ic)
        for (int ir = 0; ir < g.roll_count; ++ir) {
          const fins::FinSetLoads l = table.node(im, ia, ic, ir);
          cell(g.mach[im]);
          cell(rad_to_deg(g.alpha[ia]));
          cell(rad_to_deg(g.cant[ic]));
          cell(360.0 * ir / g.roll_count);  // the roll nodes: uniform over [0, 360)
          for (double c : {l.roll_moment, l.axial_force, l.normal_force, l.side_force, l.pitch_moment, l.yaw_moment,
                           l.peak_fin_normal_force, l.roll_damping, l.pitch_damping, l.magnus_side_force,
                           l.magnus_yaw_moment, l.roll_rate_normal_force, l.roll_rate_pitch_moment})
            cell(c);
          out += status_name(l.status);
          out += '\n';
        }
  return out;
}

bool is_fin_table_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  return static_cast<bool>(std::getline(in, line)) && line.rfind("mach,alpha_deg,cant_deg,roll_deg,", 0) == 0;
}

}  // namespace spinfin::cli
