#include "engine/vehicle/body_table_file.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "engine/core/atomic_file.hpp"
#include "engine/core/binary_io.hpp"
#include "engine/core/status.hpp"

namespace spinfin::vehicle {
namespace {

// 2: format 1 with the content checksum at the end (binary_io.hpp).
constexpr char kMagic[8] = {'S', 'P', 'F', 'N', 'B', 'O', 'D', '2'};
constexpr int kNodeValues = 5;   // CA, CN, Cm, Cmq, status
constexpr int kSlopeValues = 2;  // CN_alpha, Cm_alpha

}  // namespace

std::string body_table_file_name(std::uint64_t key) {
  char name[64];
  std::snprintf(name, sizeof name, "body-table-%016llx.bin", static_cast<unsigned long long>(key));
  return name;
}

void save_body_table(const std::string& path, const flight::TabulatedBodyAero& table, std::uint64_t key) {
  std::vector<double> nodes, slopes;
  nodes.reserve(table.nodes().size() * kNodeValues);
  for (const flight::BodyCoefficients& n : table.nodes())
    nodes.insert(nodes.end(), {n.axial, n.normal, n.pitching, n.pitch_damping, static_cast<double>(n.status)});
  for (const flight::StaticStability& s : table.slopes()) slopes.insert(slopes.end(), {s.normal_slope, s.pitching_slope});
  std::ostringstream o(std::ios::binary);
  o.write(kMagic, sizeof kMagic);
  binary::put(o, key);
  binary::put_vector(o, table.mach());
  binary::put_vector(o, table.alpha());
  binary::put_vector(o, nodes);
  binary::put_vector(o, slopes);
  write_file_atomically(path, binary::with_checksum(std::move(o).str()));
}

std::optional<flight::TabulatedBodyAero> load_body_table(const std::string& path, std::uint64_t key, std::string* damage) {
  {  // magic and key first: a stale or foreign file is told without reading it whole
    std::ifstream head(path, std::ios::binary);
    char magic[sizeof kMagic];
    std::uint64_t stored_key = 0;
    if (!head.read(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0 ||
        !binary::get(head, stored_key) || stored_key != key)
      return std::nullopt;
  }
  const auto damaged = [&](const std::string& why) -> std::optional<flight::TabulatedBodyAero> {
    if (damage) *damage = why;
    return std::nullopt;
  };
  constexpr std::uint64_t kMax = 1ull << 24;
  const std::optional<std::string> bytes = binary::read_checksummed(path, 64 * kMax * 8, damage);
  if (!bytes) return std::nullopt;
  std::istringstream in(*bytes, std::ios::binary);
  in.ignore(sizeof kMagic + sizeof key);
  std::vector<double> mach, alpha, nodes, slopes;
  if (!binary::get_vector(in, mach, kMax) || !binary::get_vector(in, alpha, kMax) ||
      !binary::get_vector(in, nodes, kMax * kNodeValues) || !binary::get_vector(in, slopes, kMax * kSlopeValues))
    return damaged("it ends early");
  if (mach.empty() || alpha.empty() || nodes.size() != mach.size() * alpha.size() * kNodeValues ||
      slopes.size() != mach.size() * kSlopeValues)
    return damaged("its node count does not match its grid");
  for (const std::vector<double>* v : {&mach, &alpha, &nodes, &slopes})
    if (const long i = binary::first_non_finite(*v); i >= 0)
      return damaged("it holds a value that is not finite (entry " + std::to_string(i) + ")");
  std::vector<flight::BodyCoefficients> n(mach.size() * alpha.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double* v = &nodes[i * kNodeValues];
    const double status = v[4];
    if (!(status >= 0.0 && status < static_cast<double>(all_statuses.size())) || status != static_cast<int>(status))
      return damaged("it holds an unknown status at node " + std::to_string(i));
    n[i] = flight::BodyCoefficients{v[0], v[1], v[2], static_cast<Status>(static_cast<int>(status)), v[3]};
  }
  std::vector<flight::StaticStability> s(mach.size());
  for (std::size_t i = 0; i < s.size(); ++i) s[i] = {slopes[i * kSlopeValues], slopes[i * kSlopeValues + 1]};
  try {
    return flight::TabulatedBodyAero(std::move(mach), std::move(alpha), std::move(n), std::move(s));
  } catch (const std::invalid_argument&) {
    return damaged("its grids are not increasing");
  }
}

}  // namespace spinfin::vehicle
