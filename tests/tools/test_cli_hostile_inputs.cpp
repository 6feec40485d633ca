// Issue 25, hostile inputs: readers linear in their input (a 1e6-entry list whose entry 1 is bad
// is refused at once: before, the JSON reader alone was quadratic and took minutes), work bounded
// before it starts ("$file" fan-out, fins per vehicle, the least step count of a flight), messages
// that print the rejected value visibly (a NUL as \u0000, 1e308 as a number, the name that was
// rejected rather than the path) and name their JSON path, start states no flight can leave
// refused naming the key, and cached tables checked on read (a damaged or non-finite table is
// rebuilt with a note, never used). No assertion here depends on timing: a quadratic reader would
// run into ctest's per-test timeout instead.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/core/fnv1a.hpp"
#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::size_t kMillion = 1'000'000;

json demo_scenario() { return json::parse(slurp(source_path("configs/scenarios/linear-reentry-demo.json"))); }

// `[item(0), item(1), ...]` written straight as text: a million entries in about a second.
template <class Item>
std::string json_list(std::size_t n, Item item) {
  std::string text = "[";
  text.reserve(n * 40);
  for (std::size_t i = 0; i < n; ++i) {
    if (i) text += ',';
    text += item(i);
  }
  return text + "]";
}

// A document with `list_text` spliced in where `marker` (a string value) stands.
std::string with_list(const json& doc, const std::string& marker, const std::string& list_text) {
  std::string text = doc.dump();
  const std::string quoted = "\"" + marker + "\"";
  text.replace(text.find(quoted), quoted.size(), list_text);
  return text;
}

std::size_t lines_in(const std::string& text) { return lines_of(text).size(); }

TEST(CliHostileInputs, AMillionEntrySpinScheduleWithABadSecondEntryIsRefusedAtOnce) {
  TempDir dir("hostile-schedule");
  json s = demo_scenario();
  s["control"]["spin_schedule"] = "LIST";
  const std::string list = json_list(kMillion, [](std::size_t i) {
    std::string item = "{\"time_s\": ";
    item += std::to_string(i == 1 ? 0 : i);
    item += ", \"spin_hz\": 3}";
    return item;
  });
  write_text(dir.path() / "s.json", with_list(s, "LIST", list));
  const auto r = run_cli("fly " + (dir / "s.json") + " --out " + (dir / "o"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("/control/spin_schedule/1/time_s: times must increase"));
}

TEST(CliHostileInputs, AMillionParametersWithABadSecondOneAreRefusedAtOnce) {
  TempDir dir("hostile-parameters");
  const json study = {{"kind", "cone"}, {"base", {{"half_angle_deg", 10}}}, {"parameters", "LIST"}};
  const std::string list = json_list(kMillion, [](std::size_t i) {
    return i == 1 ? std::string(R"({"path": "no_such_input", "values": [1]})") : std::string(R"({"path": "mach", "values": [2]})");
  });
  write_text(dir.path() / "s.json", with_list(study, "LIST", list));
  const auto r = run_cli("study " + (dir / "s.json") + " --out " + (dir / "o"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("/parameters/"));
  EXPECT_EQ(lines_in(r.err), 1u);
}

TEST(CliHostileInputs, AMillionDesignVariablesWithABadSecondOneAreRefusedAtOnce) {
  TempDir dir("hostile-variables");
  const json opt = {{"kind", "cone"},
                    {"base", {{"mach", 5}, {"half_angle_deg", 10}}},
                    {"variables", "LIST"},
                    {"objective", {{"minimize", "shock_angle_deg"}}}};
  const std::string list = json_list(kMillion, [](std::size_t i) {
    return i == 1 ? std::string(R"({"path": "mach", "min": 3, "max": 2})") : std::string(R"({"path": "mach", "min": 2, "max": 3})");
  });
  write_text(dir.path() / "o.json", with_list(opt, "LIST", list));
  const auto r = run_cli("optimize " + (dir / "o.json") + " --out " + (dir / "o"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("/variables/"));
  EXPECT_EQ(lines_in(r.err), 1u);
}

TEST(CliHostileInputs, AMillionFinVehicleIsRefusedByTheFinLimitAtOnce) {
  TempDir dir("hostile-fins");
  json vehicle = json::parse(slurp(source_path("configs/vehicles/rvrtv.json")));
  vehicle["fins"] = "LIST";
  write_text(dir.path() / "v.json", with_list(vehicle, "LIST", json_list(kMillion, [](std::size_t i) {
                                                std::string item = "{\"roll_deg\": ";
                                                item += std::to_string(i % 360);
                                                item += "}";
                                                return item;
                                              })));
  const auto r = run_cli("fins --vehicle " + (dir / "v.json") + " --mach 6 --alpha 4");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("fins: 1000000 fins, more than the 64 a vehicle may carry"));
  // 65 fins, the first count beyond the limit; 64 is read (built only if asked).
  vehicle["fins"] = json::array();
  for (int i = 0; i < 65; ++i) vehicle["fins"].push_back({{"roll_deg", i * 360.0 / 65}});
  write_text(dir.path() / "v65.json", vehicle.dump());
  const auto r65 = run_cli("fins --vehicle " + (dir / "v65.json") + " --mach 6 --alpha 4");
  EXPECT_EQ(r65.exit_code, 2);
  EXPECT_THAT(r65.err, HasSubstr("fins: 65 fins, more than the 64"));
}

TEST(CliHostileInputs, FileReferencesThatFanOutAreBoundedInTotal) {
  // 15 files, each including the next twice: 2^15 inclusions of a small file (3.7 GB before).
  TempDir dir("hostile-fanout");
  for (int k = 0; k < 15; ++k) {
    const std::string next = (fs::path("f") += std::to_string(k + 1)).string() + ".json";
    const json include = {{"$file", next}};
    write_text(dir.path() / (fs::path("f") += std::to_string(k) + ".json"), json{{"a", include}, {"b", include}}.dump());
  }
  write_text(dir.path() / "f15.json", R"({"x": 1})");
  write_text(dir.path() / "s.json", R"({"kind": "cone", "base": {"mach": 5, "half_angle_deg": 10, "extra": {"$file": "f0.json"}},
    "parameters": [{"path": "mach", "values": [2, 3]}]})");
  const auto r = run_cli("study " + (dir / "s.json") + " --out " + (dir / "o"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("the \"$file\" references of this input read more than 64 MiB or 10000 files in all"));
  EXPECT_FALSE(fs::exists(dir.path() / "o/results.csv"));
}

TEST(CliHostileInputs, AStepTooSmallForTheFlightIsRefusedBeforeFlying) {
  TempDir dir("hostile-step");
  json s = demo_scenario();
  s["integrator"]["max_step_s"] = 1e-300;
  write_text(dir.path() / "s.json", s.dump());
  const auto r = run_cli("fly " + (dir / "s.json") + " --out " + (dir / "o"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("/integrator/max_step_s: a flight of up to /stop/max_time_s = 60.0 s in steps of at most this "
                               "takes at least 6e+301 steps, more than the 1e8"));
  EXPECT_THAT(r.err, HasSubstr("(value: 1e-300)"));
  // Exactly the limit is read: the run gets as far as its output folder (unusable here, so nothing is flown).
  s["integrator"]["max_step_s"] = 60.0 / 1e8;
  write_text(dir.path() / "ok.json", s.dump());
  const auto at_limit = run_cli("fly " + (dir / "ok.json") + " --out /proc/spinfin-no-such-folder");
  EXPECT_THAT(at_limit.err, HasSubstr("--out /proc/spinfin-no-such-folder: cannot create the folder"));
}

TEST(CliHostileInputs, StartStatesNoFlightCanLeaveAreRefusedNamingTheKey) {
  TempDir dir("hostile-start");
  const auto refused = [&](const std::string& name, const std::function<void(json&)>& edit) {
    json s = demo_scenario();
    edit(s);
    write_text(dir.path() / (name + ".json"), s.dump());
    const auto r = run_cli("fly " + (dir / (name + ".json")) + " --out " + (dir / name));
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir.path() / name / "trajectory.csv")) << name;
    return r.err;
  };
  // Below the floor: flew underground for 60 s with status ok.
  EXPECT_THAT(refused("underground", [](json& s) { s["initial"]["altitude_m"] = -1000.0; }),
              HasSubstr("/initial/altitude_m: the flight starts at or below its altitude floor /stop/altitude_floor_m = 0.0 m"));
  EXPECT_THAT(refused("at-floor", [](json& s) { s["stop"]["altitude_floor_m"] = 100000.0; }),
              HasSubstr("/initial/altitude_m: the flight starts at or below its altitude floor"));
  EXPECT_THAT(refused("above-ceiling", [](json& s) { s["stop"]["altitude_ceiling_m"] = 50000.0; }),
              HasSubstr("/initial/altitude_m: the flight starts at or above its altitude ceiling"));
  // At rest: alpha 92 deg at t = 2.5e-11 s with status ok.
  EXPECT_THAT(refused("at-rest", [](json& s) { s["initial"]["speed_m_s"] = 0.0; }),
              HasSubstr("/initial/speed_m_s: outside the allowed range (0, 100000]"));
  EXPECT_THAT(refused("past-alpha-limit", [](json& s) { s["initial"]["alpha_total_deg"] = 95.0; }),
              HasSubstr("/initial/alpha_total_deg: the flight starts at or beyond its incidence limit /stop/alpha_limit_deg = 90.0"));
}

TEST(CliHostileInputs, MessagesShowTheRejectedValueVisiblyAndNameTheirPath) {
  TempDir dir("hostile-messages");
  {  // a NUL in a key cut the line at it ("spinfin: error: /ab")
    json s = demo_scenario();
    s["initial"][std::string("spin\0hz", 7)] = 3.0;
    write_text(dir.path() / "nul.json", s.dump());
    const auto r = run_cli("fly " + (dir / "nul.json") + " --out " + (dir / "o"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_THAT(r.err, HasSubstr("/initial/spin\\u0000hz: unknown key")) << r.err;
    EXPECT_EQ(r.err.find('\0'), std::string::npos);
  }
  {  // a NUL in a "$file" name
    write_text(dir.path() / "nulfile.json", R"({"kind": "cone", "base": {"$file": "a\u0000b.json"}, "parameters": []})");
    const auto r = run_cli("study " + (dir / "nulfile.json") + " --out " + (dir / "o"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_THAT(r.err, HasSubstr("a\\u0000b.json")) << r.err;
  }
  {  // a bad column name printed the path ("mach") as the value
    write_text(dir.path() / "name.json", R"({"kind": "cone", "base": {"half_angle_deg": 10},
      "parameters": [{"path": "mach", "name": "mach number!", "values": [2, 3]}]})");
    const auto r = run_cli("study " + (dir / "name.json") + " --out " + (dir / "o"));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_THAT(r.err, HasSubstr("/parameters/0/name: a column name may hold letters, digits and _ . - [ ] only (value: \"mach number!\")"));
  }
  {  // a finite range of +-1e308 printed "(value: null)": now its values are finite and the model says why
    write_text(dir.path() / "huge.json", R"({"kind": "cone", "base": {"half_angle_deg": 10},
      "parameters": [{"path": "mach", "range": {"from": -1e308, "to": 1e308, "count": 3}}]})");
    const auto r = run_cli("study " + (dir / "huge.json") + " --out " + (dir / "o"));
    EXPECT_THAT(r.err, Not(HasSubstr("null"))) << r.err;
    write_text(dir.path() / "step.json", R"({"kind": "cone", "base": {"half_angle_deg": 10},
      "parameters": [{"path": "mach", "range": {"from": -1e308, "to": 1e308, "step": 1e307}}]})");
    const auto s = run_cli("study " + (dir / "step.json") + " --quiet --out " + (dir / "s"));
    EXPECT_THAT(s.err, Not(HasSubstr("more than 2^53 values"))) << "21 values, not 2^53: " << s.err;
    // The values are read (21 of them, the ends exact) and the first is refused by the kind's range.
    EXPECT_THAT(s.err, HasSubstr("/parameters/0/range: with mach = -1e+308: /base/mach: value -1e+308 is outside [1.00000001, 100]"));
  }
  {  // fins at different stations named no path
    json vehicle = json::parse(slurp(source_path("configs/vehicles/rvrtv.json")));
    vehicle["fins"][1]["station"] = 1.0;
    write_text(dir.path() / "stations.json", vehicle.dump());
    const auto r = run_cli("fins --vehicle " + (dir / "stations.json") + " --mach 6 --alpha 4");
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_THAT(r.err, HasSubstr("fins[1].station: this fin's centre (1 calibers from the nose tip) is not at fins[0]'s"));
    EXPECT_THAT(r.err, HasSubstr("fins at different axial stations are not supported"));
  }
}

TEST(CliHostileInputs, ADamagedCachedTableIsRebuiltWithANoteNeverUsed) {
  TempDir dir("hostile-cache");
  const std::string scenario = source_path("configs/scenarios/paper-blunt-fixed-cant.json");
  const std::string cache = dir / "cache";
  ASSERT_EQ(run_cli("fly " + scenario + " --out " + (dir / "a") + " --cache-dir " + cache).exit_code, 0);
  const std::string reference = slurp(dir.path() / "a/trajectory.csv");
  fs::path fin_table;
  for (const auto& e : fs::directory_iterator(cache))
    if (e.path().filename().string().rfind("fin-table-", 0) == 0) fin_table = e.path();
  ASSERT_FALSE(fin_table.empty());
  // 1. One byte flipped in the middle of the nodes: the checksum tells.
  {
    std::string table = slurp(fin_table);
    table[table.size() / 2] ^= 0x10;
    write_text(fin_table, table);
  }
  auto r = run_cli("fly " + scenario + " --out " + (dir / "b") + " --cache-dir " + cache);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("spinfin: note: the cached table " + fin_table.string() +
                               " was not used and is rebuilt: its checksum does not match its contents"));
  EXPECT_EQ(slurp(dir.path() / "b/trajectory.csv"), reference);
  // 2. Nodes of NaN with a checksum made to match (the issue's table of NaN, ended not_converged at t = 0).
  {
    std::string table = slurp(fin_table);
    std::string body = table.substr(0, table.size() - 8);
    const double nan = std::nan("");
    for (std::size_t at = body.size() - 800; at + 8 <= body.size(); at += 8) std::memcpy(&body[at], &nan, 8);
    const std::uint64_t sum = fnv1a64(body);
    write_text(fin_table, body + std::string(reinterpret_cast<const char*>(&sum), 8));
  }
  r = run_cli("fly " + scenario + " --out " + (dir / "c") + " --cache-dir " + cache);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("was not used and is rebuilt: it holds a value that is not finite"));
  EXPECT_EQ(slurp(dir.path() / "c/trajectory.csv"), reference);
  // 3. A current table is reused, without a note.
  r = run_cli("fly " + scenario + " --out " + (dir / "d") + " --cache-dir " + cache);
  EXPECT_THAT(r.err, Not(HasSubstr("note:")));
  EXPECT_THAT(r.err, HasSubstr("fin table reused"));
}

}  // namespace
}  // namespace spinfin::test
