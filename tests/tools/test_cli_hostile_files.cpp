// Issue 25, hostile files and paths: no command writes through a symbolic link it did not create
// (lock files, temporaries, outputs: refused with exit 2 naming the link, the file it points to
// unchanged), the user's own --out link to a folder keeps working, a killed run's temporaries
// are removed by the next run of the folder, `spinfin plot` follows the output rules (temporary +
// rename, one line, exit 1 on a write error, exit 2 on an unwritable folder or a link, never a
// traceback), and `table --csv` replaces only its own kind of file unless --force.
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

const char* kSmallConeStudy = R"({"kind": "cone",
  "parameters": [{"path": "mach", "range": {"from": 2, "to": 10, "count": 5}},
                 {"path": "half_angle_deg", "range": {"from": 5, "to": 25, "count": 5}}]})";

std::size_t lines_in(const std::string& text) { return lines_of(text).size(); }

// A file outside every output folder, and a link to it at `link`.
struct Planted {
  Planted(const TempDir& dir, const fs::path& link) : outside(dir.path() / "outside.txt") {
    write_text(outside, "precious, not spinfin's");
    fs::create_directories(link.parent_path());
    fs::create_symlink(outside, link);
  }
  bool untouched() const { return slurp(outside) == "precious, not spinfin's"; }
  fs::path outside;
};

TEST(CliHostileFiles, ALockFileThatIsALinkStopsEveryWriterAndItsTargetIsKept) {
  TempDir dir("hostile-lock");
  write_text(dir.path() / "s.json", kSmallConeStudy);
  const std::string demo = source_path("configs/scenarios/linear-reentry-demo.json");
  for (const std::string& command : std::vector<std::string>{"study " + (dir / "s.json") + " --quiet --out " + (dir / "study"),
                                    "fly " + demo + " --out " + (dir / "fly")}) {
    const std::string folder = command.substr(command.rfind(' ') + 1);
    const Planted planted(dir, fs::path(folder) / ".spinfin.lock");
    const auto r = run_cli(command);
    EXPECT_EQ(r.exit_code, 2) << command << r.err;
    EXPECT_THAT(r.err, HasSubstr(".spinfin.lock is a symbolic link")) << command;
    EXPECT_EQ(lines_in(r.err), 1u) << r.err;
    EXPECT_TRUE(planted.untouched()) << command;
    fs::remove(planted.outside);
  }
  const Planted planted(dir, dir.path() / "t.bin.lock");
  const auto r = run_cli("table --vehicle " + source_path("configs/vehicles/rvrtv.json") + " --mach 4 --alpha 0,2 --cant 0 --out " +
                         (dir / "t.bin"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("t.bin.lock is a symbolic link"));
  EXPECT_TRUE(planted.untouched());
}

TEST(CliHostileFiles, AnOutputNameThatIsALinkIsRefusedBeforeAnyWork) {
  TempDir dir("hostile-outputs");
  const std::string demo = source_path("configs/scenarios/linear-reentry-demo.json");
  {  // fly: trajectory.csv planted as a link (the issue: fly overwrote the outside file)
    const Planted planted(dir, dir.path() / "fly/trajectory.csv");
    const auto r = run_cli("fly " + demo + " --out " + (dir / "fly") + " --force");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr((dir / "fly/trajectory.csv") + " is a symbolic link"));
    EXPECT_TRUE(planted.untouched());
    EXPECT_TRUE(fs::is_symlink(dir.path() / "fly/trajectory.csv"));
    EXPECT_FALSE(fs::exists(dir.path() / "fly/summary.json"));
    fs::remove(planted.outside);
  }
  {  // table --out and --csv
    const std::string vehicle = source_path("configs/vehicles/rvrtv.json");
    const Planted planted(dir, dir.path() / "table/t.bin");
    const auto r = run_cli("table --vehicle " + vehicle + " --mach 4 --alpha 0,2 --cant 0 --out " + (dir / "table/t.bin"));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr("t.bin is a symbolic link"));
    EXPECT_TRUE(planted.untouched());
    fs::remove(planted.outside);
    const Planted csv(dir, dir.path() / "table/t.csv");
    const auto c = run_cli("table --vehicle " + vehicle + " --mach 4 --alpha 0,2 --cant 0 --out " + (dir / "table/u.bin") +
                           " --csv " + (dir / "table/t.csv") + " --force");
    EXPECT_EQ(c.exit_code, 2) << c.err;
    EXPECT_THAT(c.err, HasSubstr("t.csv is a symbolic link"));
    EXPECT_TRUE(csv.untouched());
    EXPECT_FALSE(fs::exists(dir.path() / "table/u.bin"));  // refused before the build
    fs::remove(csv.outside);
  }
  {  // study: --resume through a results.csv link appended rows to the outside file
    write_text(dir.path() / "s.json", kSmallConeStudy);
    ASSERT_EQ(run_cli("study " + (dir / "s.json") + " --quiet --out " + (dir / "study")).exit_code, 0);
    fs::rename(dir.path() / "study/results.csv", dir.path() / "results.csv");
    fs::create_symlink(dir.path() / "results.csv", dir.path() / "study/results.csv");
    const std::string before = slurp(dir.path() / "results.csv");
    const auto r = run_cli("study " + (dir / "s.json") + " --quiet --resume --out " + (dir / "study"));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr("results.csv is a symbolic link"));
    EXPECT_EQ(slurp(dir.path() / "results.csv"), before);
  }
}

TEST(CliHostileFiles, AnOutFolderThatIsALinkToAnEmptyFolderIsTheUsersChoice) {
  TempDir dir("hostile-out-link");
  fs::create_directories(dir.path() / "real");
  fs::create_directory_symlink(dir.path() / "real", dir.path() / "alias");
  const auto r = run_cli("fly " + source_path("configs/scenarios/linear-reentry-demo.json") + " --out " + (dir / "alias"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "real/trajectory.csv"));
  EXPECT_TRUE(fs::is_regular_file(dir.path() / "real/summary.json"));
}

TEST(CliHostileFiles, AKilledRunsTemporariesAreRemovedByTheNextRunOfTheFolder) {
  TempDir dir("hostile-stale");
  const std::string demo = source_path("configs/scenarios/linear-reentry-demo.json");
  ASSERT_EQ(run_cli("fly " + demo + " --out " + (dir / "fly")).exit_code, 0);
  // What a fly killed while writing leaves: its pid (long gone: above the kernel's pid_max) in the name.
  write_text(dir.path() / "fly/trajectory.csv.999999999.0123456789abcdef.tmp", std::string(1 << 20, 'x'));
  write_text(dir.path() / "fly/summary.json.999999999.tmp", "{");
  const auto r = run_cli("fly " + demo + " --out " + (dir / "fly"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& e : fs::directory_iterator(dir.path() / "fly")) EXPECT_NE(e.path().extension(), ".tmp") << e.path();
}

TEST(CliHostileFiles, TableCsvReplacesOnlyItsOwnKindOfFileUnlessForced) {
  TempDir dir("hostile-table-csv");
  const std::string table = "table --vehicle " + source_path("configs/vehicles/rvrtv.json") +
                            " --mach 4 --alpha 0,2 --cant 0 --out " + (dir / "t.bin") + " --csv " + (dir / "notes.csv");
  write_text(dir.path() / "notes.csv", "my,own\n1,2\n");
  const auto refused = run_cli(table);
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_THAT(refused.err, HasSubstr("--csv " + (dir / "notes.csv") + " exists and is not a spinfin fin-table CSV"));
  EXPECT_EQ(slurp(dir.path() / "notes.csv"), "my,own\n1,2\n");
  ASSERT_EQ(run_cli(table + " --force").exit_code, 0);
  const std::string written = slurp(dir.path() / "notes.csv");
  EXPECT_THAT(written, ::testing::StartsWith("mach,alpha_deg,cant_deg,roll_deg,"));
  ASSERT_EQ(run_cli(table).exit_code, 0) << "its own file is replaced without --force";
  EXPECT_EQ(slurp(dir.path() / "notes.csv"), written);
}

class CliPlotOutputs : public ::testing::Test {
 protected:
  void SetUp() override {
    write_text(dir.path() / "s.json", kSmallConeStudy);
    ASSERT_EQ(run_cli("study " + (dir / "s.json") + " --quiet --out " + (dir / "study")).exit_code, 0);
  }
  TempDir dir{"hostile-plot"};
};

TEST_F(CliPlotOutputs, AWriteErrorIsOneLineAndExitOneWithTheEarlierPictureIntact) {
  ASSERT_EQ(run_cli("plot " + (dir / "study")).exit_code, 0);
  const std::string before = slurp(dir.path() / "study/plot.png");
  ASSERT_GT(before.size(), 8u * 1024u);
  // Every file capped at 8 KiB, as a full disk (the issue: plot.png truncated in place, a 48-line traceback).
  const auto r = run_cli_with_file_limit("plot " + (dir / "study"), 8);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("spinfin plot: error: cannot write " + (dir / "study/plot.png")));
  EXPECT_THAT(r.err, Not(HasSubstr("Traceback")));
  EXPECT_EQ(lines_in(r.err), 1u) << r.err;
  EXPECT_EQ(slurp(dir.path() / "study/plot.png"), before);
  for (const auto& e : fs::directory_iterator(dir.path() / "study")) EXPECT_NE(e.path().extension(), ".tmp") << e.path();
}

TEST_F(CliPlotOutputs, AnUnwritableFolderOrALinkIsExitTwoBeforeDrawing) {
  // /proc/self: a folder nobody may create files in, root included.
  const auto ro = run_cli("plot " + (dir / "study") + " --out /proc/self/plot.png");
  EXPECT_EQ(ro.exit_code, 2) << ro.err;
  EXPECT_THAT(ro.err, HasSubstr("spinfin plot: error: the folder /proc/self"));
  EXPECT_THAT(ro.err, Not(HasSubstr("Traceback")));
  EXPECT_EQ(lines_in(ro.err), 1u) << ro.err;
  write_text(dir.path() / "outside.png", "precious");
  fs::create_symlink(dir.path() / "outside.png", dir.path() / "study/plot.png");
  const auto link = run_cli("plot " + (dir / "study"));
  EXPECT_EQ(link.exit_code, 2) << link.err;
  EXPECT_THAT(link.err, HasSubstr("plot.png is a symbolic link"));
  EXPECT_EQ(slurp(dir.path() / "outside.png"), "precious");
}

}  // namespace
}  // namespace spinfin::test
