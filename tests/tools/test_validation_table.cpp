// tools/report/validation_table.py (issue 11): docs/validation.md names the commit it was made
// at, and a run that records fewer checks than the committed file fails, listing the missing
// ones and leaving the file as it was, unless the reason is given (then written into the file).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/studies/study_test_support.hpp"
#include "tests/support/run_cli.hpp"

namespace spinfin::test {
namespace {

using ::testing::HasSubstr;

// A log line as tests/support/validation.cpp writes it (8 tab-separated fields).
std::string log_line(const std::string& test, const std::string& quantity) {
  return test + "\t" + quantity + "\tref\t1\t1\t0\t0.1\tyes\n";
}

class ValidationTable : public ::testing::Test {
 protected:
  ValidationTable() : dir_("validation-table") {
    std::filesystem::create_directories(dir_.path() / "docs");
    git("init -q && git config user.email t@t && git config user.name t");
  }
  CliResult git(const std::string& args) { return run_command("cd " + dir_.path().string() + " && git " + args); }
  // Runs the script on a log of `lines`, with `env` prefixed (e.g. a reason).
  CliResult table(const std::string& lines, const std::string& env = "") {
    write_text(dir_.path() / "log.tsv", lines);
    return run_command(env + " python3 " + source_path("tools/report/validation_table.py") + " " + (dir_ / "log.tsv") +
                       " " + (dir_ / "docs/validation.md"));
  }
  std::string record() { return slurp(dir_.path() / "docs/validation.md"); }
  TempDir dir_;
};

TEST_F(ValidationTable, RecordsTheCommitAndRefusesFewerChecksWithoutAReason) {
  const std::string three = log_line("A.One", "x") + log_line("A.Two", "y") + log_line("B.Three", "z | w");
  ASSERT_EQ(table(three).exit_code, 0);
  git("add docs/validation.md && git commit -q -m record");
  const std::string head = git("rev-parse --short=12 HEAD").out.substr(0, 12);
  ASSERT_EQ(table(three).exit_code, 0);  // as many: fine, and the commit is named
  EXPECT_THAT(record(), HasSubstr("3 checks, 0 outside tolerance. Generated "));
  EXPECT_THAT(record(), HasSubstr("at commit " + head + "."));  // only the record itself changed

  const std::string before = record();
  const CliResult fewer = table(log_line("A.One", "x") + log_line("A.Two", "y"));
  EXPECT_EQ(fewer.exit_code, 1);
  EXPECT_THAT(fewer.err, HasSubstr("2 checks, fewer than the 3 of the committed docs/validation.md"));
  EXPECT_THAT(fewer.err, HasSubstr("B.Three: z \\| w"));  // the missing one, by name
  EXPECT_EQ(record(), before);                             // left as it was

  const CliResult reasoned = table(log_line("A.One", "x") + log_line("A.Two", "y"),
                                   "SPINFIN_VALIDATION_FEWER_REASON='B.Three retired: model replaced'");
  EXPECT_EQ(reasoned.exit_code, 0) << reasoned.err;
  EXPECT_THAT(record(), HasSubstr("1 fewer than the previous record (3): B.Three retired: model replaced."));
}

TEST_F(ValidationTable, AChangedTreeIsNamedAsSuch) {
  write_text(dir_.path() / "tracked.txt", "a");
  git("add tracked.txt && git commit -q -m tracked");
  write_text(dir_.path() / "tracked.txt", "b");
  ASSERT_EQ(table(log_line("A.One", "x")).exit_code, 0);  // nothing committed to compare with
  EXPECT_THAT(record(), HasSubstr(" with uncommitted changes."));
}

}  // namespace
}  // namespace spinfin::test
