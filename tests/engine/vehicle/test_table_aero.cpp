// The one entry that assembles a flight's table aerodynamics (engine/vehicle/table_aero.hpp):
// tables shared through a store by key, built once per key; keys that change exactly with what
// makes the tables; the same coefficients whether built here, shared or read from a file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

#include "engine/core/units.hpp"
#include "engine/vehicle/table_aero.hpp"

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

}  // namespace
}  // namespace spinfin::vehicle
