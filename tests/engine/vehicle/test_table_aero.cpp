// The one entry that assembles a flight's table aerodynamics (engine/vehicle/table_aero.hpp):
// tables shared through a store by key, built once per key; keys that change exactly with what
// makes the tables; the same coefficients whether built here, shared or read from a file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <oneapi/tbb/parallel_for.h>

#include "engine/core/units.hpp"
#include "engine/vehicle/body_table_file.hpp"
#include "engine/vehicle/table_aero.hpp"
#include "engine/core/atomic_file.hpp"

namespace spinfin::vehicle {
namespace {

// The paper's blunt 10 deg cone (eta 0.25, Rb 0.2 m) with four area-only fins at the base.
Vehicle paper_vehicle() {
  Vehicle v;
  v.geometry = body::SphereCone{deg_to_rad(10.0), 0.2, 0.25};
  fins::Fin f;
  f.area_fraction = 0.01;
  f.roll_arm = 0.5;
  f.axial_arm = 1.3;
  v.fins = fins::four_fin(f);
  return v;
}

TableAeroOptions small_tables() {
  TableAeroOptions o;
  o.moment_reference_calibers = 1.2;
  o.fin_grid.mach = {4.0, 8.0};
  o.fin_grid.alpha = {0.0, deg_to_rad(5.0), deg_to_rad(10.0)};
  o.fin_grid.cant = {deg_to_rad(-2.0), deg_to_rad(2.0)};
  o.fin_grid.roll_count = 8;
  o.damping.pitch = -0.1;
  return o;
}

// A store that counts the builds it is asked for, per key.
class CountingStore final : public TableStore {
 public:
  std::shared_ptr<const flight::TabulatedBodyAero> body_table(
      std::uint64_t key, const std::function<flight::TabulatedBodyAero()>& build) override {
    auto& slot = bodies[key];
    if (!slot) {
      slot = std::make_shared<const flight::TabulatedBodyAero>(build());
      ++body_builds;
    }
    return slot;
  }
  std::shared_ptr<const fins::AeroTable> fin_table(std::uint64_t key,
                                                   const std::function<fins::AeroTable()>& build) override {
    auto& slot = fin_tables[key];
    if (!slot) {
      slot = std::make_shared<const fins::AeroTable>(build());
      ++fin_builds;
    }
    return slot;
  }
  std::map<std::uint64_t, std::shared_ptr<const flight::TabulatedBodyAero>> bodies;
  std::map<std::uint64_t, std::shared_ptr<const fins::AeroTable>> fin_tables;
  int body_builds = 0, fin_builds = 0;
};

flight::FlightCondition condition() {
  flight::FlightCondition c;
  c.mach = 6.3;
  c.dynamic_pressure_Pa = 5e4;
  c.speed_m_s = 2000.0;
  c.alpha_total = deg_to_rad(7.0);
  c.roll_orientation = 0.4;
  c.body_rates = {3.0, 0.2, -0.1};
  c.cant = deg_to_rad(1.0);
  c.reference_length_m = 0.4;
  return c;
}

TEST(TableAero, AStoreBuildsEachTableOncePerKey) {
  CountingStore store;
  const Vehicle v = paper_vehicle();
  const TableAeroOptions o = small_tables();
  const auto a = table_aero(v, o, &store, 2);
  TableAeroOptions damped = o;  // damping and trim are per flight: the same tables
  damped.damping.pitch = -0.3;
  damped.trim.trim_alpha = deg_to_rad(1.0);
  const auto b = table_aero(v, damped, &store, 2);
  EXPECT_EQ(store.body_builds, 1);
  EXPECT_EQ(store.fin_builds, 1);
  EXPECT_EQ(a->fin_table(), b->fin_table());
  // Another cant grid is another fin table on the same body table ...
  TableAeroOptions wider = o;
  wider.fin_grid.cant = {deg_to_rad(-4.0), deg_to_rad(4.0)};
  EXPECT_EQ(body_table_key(v, wider), body_table_key(v, o));
  EXPECT_NE(fin_table_key(v, wider), fin_table_key(v, o));
  (void)table_aero(v, wider, &store, 2);
  EXPECT_EQ(store.body_builds, 1);
  EXPECT_EQ(store.fin_builds, 2);
  // ... another moment reference or bluntness another body table.
  TableAeroOptions aft = o;
  aft.moment_reference_calibers = 1.4;
  EXPECT_NE(body_table_key(v, aft), body_table_key(v, o));
  Vehicle sharper = v;
  sharper.geometry.bluntness = 0.1;
  EXPECT_NE(body_table_key(sharper, o), body_table_key(v, o));
  EXPECT_NE(fin_table_key(sharper, o), fin_table_key(v, o));
  // A bare body needs no fin table.
  TableAeroOptions bare = o;
  bare.with_fins = false;
  const auto c = table_aero(v, bare, &store, 2);
  EXPECT_EQ(c->fin_table(), nullptr);
  EXPECT_FALSE(c->entropy_swallowed_fraction(6.0).has_value());
  EXPECT_EQ(store.fin_builds, 2);
}

TEST(TableAero, BuiltSharedAndReadFromAFileGiveTheSameCoefficients) {
  const Vehicle v = paper_vehicle();
  TableAeroOptions o = small_tables();
  const auto direct = table_aero(v, o, nullptr, 2);
  EXPECT_TRUE(direct->fin_table_file().path.empty());
  CountingStore store;
  const auto shared = table_aero(v, o, &store, 2);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "spinfin-test-table-aero";
  std::filesystem::remove_all(dir);
  o.cache_dir = dir.string();
  const auto saved = table_aero(v, o, nullptr, 2);
  const auto read = table_aero(v, o, nullptr, 2);
  EXPECT_FALSE(saved->fin_table_file().reused);
  EXPECT_TRUE(read->fin_table_file().reused);
  EXPECT_EQ(read->fin_table_file().path, saved->fin_table_file().path);
  EXPECT_TRUE(std::filesystem::exists(read->fin_table_file().path));
  EXPECT_FALSE(saved->body_table_file().reused);  // the body table is cached beside it
  EXPECT_TRUE(read->body_table_file().reused);
  EXPECT_EQ(std::filesystem::path(read->body_table_file().path).filename().string(),
            body_table_file_name(body_table_key(v, o)));
  EXPECT_TRUE(direct->body_table_file().path.empty());
  // The file is named by the fin table's key.
  char name[64];
  std::snprintf(name, sizeof name, "fin-table-%016llx.bin", static_cast<unsigned long long>(fin_table_key(v, o)));
  EXPECT_EQ(std::filesystem::path(read->fin_table_file().path).filename().string(), name);
  const flight::AeroCoefficients ref = direct->coefficients(condition());
  EXPECT_GT(std::abs(ref.moment.x()), 0.0);  // a rolling moment from the fins
  for (const TableAero* m : {shared.get(), saved.get(), read.get()}) {
    const flight::AeroCoefficients c = m->coefficients(condition());
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(c.force[k], ref.force[k]);
      EXPECT_EQ(c.moment[k], ref.moment[k]);
    }
    EXPECT_EQ(m->entropy_swallowed_fraction(6.3), direct->entropy_swallowed_fraction(6.3));
  }
  std::filesystem::remove_all(dir);
}

// The fin slopes of every output row come from a per-Mach-node precomputation
// (TableFinAero::static_slopes); the second method is the direct four-lookup secant
// (flight::fin_static_slopes). Lookups are linear in Mach between nodes and clamped beyond, so
// the two agree to rounding between, at and beyond the nodes; a precomputation at the wrong
// nodes, or one clamped differently, would be off by the slopes' Mach variation (percent).
TEST(TableAero, PrecomputedFinSlopesAreTheDirectLookupsAtEveryMach) {
  const Vehicle v = paper_vehicle();
  TableAeroOptions o = small_tables();
  o.fin_grid.mach = {2.0, 4.0, 8.0};
  const auto aero = table_aero(v, o, nullptr, 2);
  const flight::TableFinAero<fins::AeroTable> fins(*aero->fin_table(), flight::FinModelMode::full);
  double spread = 0.0;
  const double first = flight::fin_static_slopes(fins, 2.0).normal_slope;
  for (const double mach : {1.0, 2.0, 2.7, 3.999, 4.0, 5.5, 8.0, 11.0}) {
    const flight::StaticStability direct = flight::fin_static_slopes(fins, mach);
    const flight::StaticStability fast = fins.static_slopes(mach);
    EXPECT_NEAR(fast.normal_slope, direct.normal_slope, 1e-14 * std::abs(direct.normal_slope)) << mach;
    EXPECT_NEAR(fast.pitching_slope, direct.pitching_slope, 1e-14 * std::abs(direct.pitching_slope)) << mach;
    spread = std::max(spread, std::abs(direct.normal_slope - first));
  }
  EXPECT_GT(spread, 1e-3 * std::abs(first));  // the slopes do vary with Mach: the check has teeth
  EXPECT_LT(flight::fin_static_slopes(fins, 4.0).pitching_slope, 0.0);  // aft fins stabilise
}

// The entropy-swallowed fraction is computed per fin-table Mach node on first use, possibly by
// many flights' threads at once: at the nodes it is the direct vehicle::entropy_swallowed_fraction,
// between them linear, and the same whether asked first in parallel or serially.
TEST(TableAero, SwallowedFractionsAreTheDirectOnesWhenFirstAskedInParallel) {
  const Vehicle v = paper_vehicle();
  TableAeroOptions o = small_tables();
  o.fin_grid.mach = {2.0, 3.0, 4.5, 6.0, 8.0};
  const auto parallel = table_aero(v, o, nullptr, 2), serial = table_aero(v, o, nullptr, 2);
  std::vector<double> machs;
  for (int k = 0; k < 64; ++k) machs.push_back(1.5 + 0.11 * k);
  std::vector<double> got(machs.size());
  tbb::parallel_for(std::size_t{0}, machs.size(), [&](std::size_t k) { got[k] = *parallel->entropy_swallowed_fraction(machs[k]); });
  FinModelOptions fm;  // the fin model of these options (table_aero.cpp: their Reynolds number)
  fm.reynolds_per_metre = o.reynolds_per_metre;
  for (std::size_t k = 0; k < machs.size(); ++k) EXPECT_EQ(got[k], *serial->entropy_swallowed_fraction(machs[k])) << machs[k];
  for (const double node : o.fin_grid.mach)
    EXPECT_EQ(*parallel->entropy_swallowed_fraction(node), vehicle::entropy_swallowed_fraction(v, fm, node)) << node;
}

// The roll balance's sweep (AeroModel::turned_coefficients): the table model evaluates the body
// and trim once and the fins from one roll slice of the fin table (fins::AeroTableRollSlice);
// the second method is coefficients() of each turned condition (flight::turned_condition).
// A slice at the wrong Mach / alpha / cant cell, a roll weight off by a node, damping on
// unturned rates, a trim or status lost in the shared parts would each be off by far more than
// rounding; the turns move the coefficients by percent, so the check has teeth.
TEST(TableAero, TheTurnedSweepIsEachTurnedConditionsCoefficients) {
  const Vehicle v = paper_vehicle();
  TableAeroOptions o = small_tables();
  o.trim = {deg_to_rad(0.8), deg_to_rad(35.0)};
  o.damping = {};  // the body's and fins' own damping, on the turned rates
  const auto aero = table_aero(v, o, nullptr, 2);
  flight::FlightCondition c;
  c.speed_m_s = 3000.0;
  c.dynamic_pressure_Pa = 2e4;
  c.body_rates = {20.0, 0.7, -1.3};
  c.reference_length_m = 0.4;
  std::vector<double> angles;
  for (int j = 0; j < 36; ++j) angles.push_back(2.0 * kPi * j / 36.0);
  angles.push_back(-0.3);
  angles.push_back(9.0);
  int compared = 0, not_ok = 0;
  for (const double mach : {3.0, 5.3, 8.0, 9.5})
    for (const double alpha : {0.0, deg_to_rad(3.7), deg_to_rad(10.0), deg_to_rad(14.0)})
      for (const double cant : {deg_to_rad(-3.0), deg_to_rad(0.9)}) {
        c.mach = mach;
        c.alpha_total = alpha;
        c.roll_orientation = 0.61;
        c.cant = cant;
        std::vector<flight::FlightCondition> turned;
        for (const double angle : angles) turned.push_back(flight::turned_condition(c, angle));
        std::vector<flight::AeroCoefficients> sweep(angles.size());
        aero->turned_coefficients(turned, sweep);
        double spread = 0.0;
        for (std::size_t k = 0; k < angles.size(); ++k) {
          const flight::AeroCoefficients ref = aero->coefficients(turned[k]);
          const double scale = ref.force.norm() + ref.moment.norm();
          for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(sweep[k].force[i], ref.force[i], 1e-13 * scale) << mach << " " << alpha << " " << k;
            EXPECT_NEAR(sweep[k].moment[i], ref.moment[i], 1e-13 * scale) << mach << " " << alpha << " " << k;
          }
          EXPECT_NEAR(sweep[k].fin_roll, ref.fin_roll, 1e-13 * scale);
          EXPECT_NEAR(sweep[k].max_fin_normal, ref.max_fin_normal, 1e-13 * std::abs(ref.max_fin_normal));
          EXPECT_NEAR(sweep[k].roll_damping, ref.roll_damping, 1e-13 * std::abs(ref.roll_damping));
          EXPECT_NEAR(sweep[k].pitch_damping, ref.pitch_damping, 1e-13 * std::abs(ref.pitch_damping));
          EXPECT_EQ(sweep[k].status, ref.status);
          not_ok += ref.status == Status::ok ? 0 : 1;
          spread = std::max(spread, (ref.moment - sweep[0].moment).norm() / scale);
          ++compared;
        }
        if (alpha > 0.0) {
          EXPECT_GT(spread, 1e-2) << mach << " " << alpha;  // the turn matters
        }
      }
  EXPECT_EQ(compared, 32 * 38);
  EXPECT_GT(not_ok, 0);  // Mach 3 and 9.5 lie outside the table: statuses are compared too
}

// Every input family of the body table moves its key (so a cached file is never read for
// another body); damping, trim, fin and cant grids do not (they are not in the body table).
TEST(TableAero, TheBodyTableKeyChangesWithEveryInputOfItsNumbers) {
  const Vehicle v = paper_vehicle();
  const TableAeroOptions o = small_tables();
  const std::uint64_t key = body_table_key(v, o);
  auto geometry = [&](auto edit) {
    Vehicle w = v;
    edit(w.geometry);
    return body_table_key(w, o);
  };
  auto options = [&](auto edit) {
    TableAeroOptions p = o;
    edit(p);
    return body_table_key(v, p);
  };
  EXPECT_NE(geometry([](body::SphereCone& g) { g.half_angle = deg_to_rad(10.5); }), key);
  EXPECT_NE(geometry([](body::SphereCone& g) { g.bluntness = 0.2; }), key);
  EXPECT_NE(geometry([](body::SphereCone& g) { g.base_radius = 0.25; }), key);
  EXPECT_NE(options([](TableAeroOptions& p) { p.moment_reference_calibers = 1.25; }), key);  // the CG station
  EXPECT_NE(options([](TableAeroOptions& p) { p.fin_grid.mach = {4.0, 9.0}; }), key);       // the body's default grid
  EXPECT_NE(options([](TableAeroOptions& p) { p.fin_grid.alpha.back() = deg_to_rad(12.0); }), key);
  EXPECT_NE(options([](TableAeroOptions& p) { p.body_mach = {4.0, 6.0, 8.0}; }), key);     // its own grids
  EXPECT_NE(options([](TableAeroOptions& p) { p.body_alpha = {0.0, 0.1}; }), key);
  // Not in the body table: per-flight damping and trim, the fin table's cant and roll grids.
  EXPECT_EQ(options([](TableAeroOptions& p) {
              p.damping.pitch = -0.5;
              p.trim.trim_alpha = 0.01;
              p.fin_grid.cant = {-0.1, 0.1};
              p.fin_grid.roll_count = 16;
              p.fins = flight::FinModelMode::cant_only;
            }),
            key);
  // The Reynolds number (the `auto` entropy model's input) changes the fins' surface state, not
  // the body's pressure integrals: the same key, and indeed the same numbers, bit for bit.
  TableAeroOptions re = o;
  re.reynolds_per_metre = 3e5;
  EXPECT_EQ(body_table_key(v, re), key);
  EXPECT_NE(fin_table_key(v, re), fin_table_key(v, o));
  re.body_mach = {6.0};
  TableAeroOptions plain = o;
  plain.body_mach = {6.0};
  const flight::TabulatedBodyAero a = build_body_table(v, plain), b = build_body_table(v, re);
  ASSERT_EQ(a.nodes().size(), b.nodes().size());
  for (std::size_t i = 0; i < a.nodes().size(); ++i) {
    EXPECT_EQ(a.nodes()[i].normal, b.nodes()[i].normal);
    EXPECT_EQ(a.nodes()[i].pitching, b.nodes()[i].pitching);
  }
}

// A body table file gives back the same table bit for bit; a file of another key, a truncated
// one or a fin table file is not read (nullopt: the caller rebuilds).
TEST(TableAero, ABodyTableFileIsReadOnlyWhenItsKeyMatches) {
  const Vehicle v = paper_vehicle();
  TableAeroOptions o = small_tables();
  o.body_alpha = {0.0, deg_to_rad(20.0), deg_to_rad(40.0)};  // a leeward-limited node: a non-ok status stored
  const flight::TabulatedBodyAero built = build_body_table(v, o, 2);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "spinfin-test-body-table-file";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "body.bin").string();
  const std::uint64_t key = body_table_key(v, o);
  save_body_table(path, built, key);
  const auto read = load_body_table(path, key);
  ASSERT_TRUE(read.has_value());
  EXPECT_EQ(read->mach(), built.mach());
  EXPECT_EQ(read->alpha(), built.alpha());
  ASSERT_EQ(read->nodes().size(), built.nodes().size());
  bool some_status = false;
  for (std::size_t i = 0; i < built.nodes().size(); ++i) {
    const flight::BodyCoefficients &x = read->nodes()[i], &y = built.nodes()[i];
    EXPECT_EQ(x.axial, y.axial);
    EXPECT_EQ(x.normal, y.normal);
    EXPECT_EQ(x.pitching, y.pitching);
    EXPECT_EQ(x.pitch_damping, y.pitch_damping);
    EXPECT_EQ(x.status, y.status);
    some_status = some_status || y.status != Status::ok;
  }
  // Built on one thread or two (one Mach node per task): the same table, bit for bit.
  const flight::TabulatedBodyAero one = build_body_table(v, o, 1);
  for (std::size_t i = 0; i < built.nodes().size(); ++i) {
    EXPECT_EQ(one.nodes()[i].normal, built.nodes()[i].normal);
    EXPECT_EQ(one.nodes()[i].pitch_damping, built.nodes()[i].pitch_damping);
    EXPECT_EQ(one.nodes()[i].status, built.nodes()[i].status);
  }
  EXPECT_TRUE(some_status) << "the 40 deg nodes should carry a non-ok status, so that its storage is tested";
  for (std::size_t i = 0; i < built.slopes().size(); ++i) {
    EXPECT_EQ(read->slopes()[i].normal_slope, built.slopes()[i].normal_slope);
    EXPECT_EQ(read->slopes()[i].pitching_slope, built.slopes()[i].pitching_slope);
  }
  EXPECT_FALSE(load_body_table(path, key + 1).has_value());
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  write_file_atomically(dir / "short.bin", bytes.substr(0, bytes.size() - 8));
  EXPECT_FALSE(load_body_table((dir / "short.bin").string(), key).has_value());
  const fins::AeroTable fins = build_fin_table(v, o, 1);
  fins.save((dir / "fins.bin").string());
  EXPECT_FALSE(load_body_table((dir / "fins.bin").string(), fins.hash()).has_value());
  EXPECT_FALSE(load_body_table((dir / "missing.bin").string(), key).has_value());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace spinfin::vehicle
