// studies/output/output_lock.hpp: one writer per output folder or file, the holder named, the
// lock file removed on release, scratch files (the lock, stale *.tmp) not counted as results.
#include <unistd.h>

#include <filesystem>
#include <functional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "studies/output/output_lock.hpp"
#include "tests/studies/study_test_support.hpp"

namespace spinfin::test {
namespace {

using ::testing::HasSubstr;
using studies::OutputDirError;
using studies::OutputLock;
namespace fs = std::filesystem;

// The message a second writer gets while `holder` runs.
std::string refusal(const std::function<void()>& second) {
  try {
    second();
  } catch (const OutputDirError& e) {
    return e.what();
  }
  return "";
}

TEST(OutputLock, SecondLockOnAFolderIsRefusedNamingTheHolder) {
  TempDir dir("lock-folder");
  const fs::path out = dir.path() / "new/out";
  {
    const OutputLock first = OutputLock::folder(out);
    EXPECT_TRUE(fs::is_directory(out));  // created
    EXPECT_TRUE(fs::exists(out / studies::kLockFile));
    const std::string why = refusal([&] { OutputLock::folder(out); });
    EXPECT_THAT(why, HasSubstr("--out " + out.string() + " is in use by another spinfin: pid " + std::to_string(::getpid())));
    EXPECT_THAT(why, HasSubstr("spinfin_tests"));  // the holder's command line
    EXPECT_THAT(why, HasSubstr(" UTC"));            // and its start time
    ASSERT_TRUE(OutputLock::holder_of_folder(out).has_value());
    EXPECT_THAT(*OutputLock::holder_of_folder(out), HasSubstr("pid " + std::to_string(::getpid())));
  }
  EXPECT_FALSE(fs::exists(out / studies::kLockFile));  // removed on release
  EXPECT_FALSE(OutputLock::holder_of_folder(out).has_value());
  const OutputLock again = OutputLock::folder(out);  // free again
}

TEST(OutputLock, AFileOutputIsLockedBesideTheFile) {
  TempDir dir("lock-file");
  const fs::path table = dir.path() / "tables/t.bin";
  const OutputLock first = OutputLock::file(table);
  EXPECT_TRUE(fs::exists(dir.path() / "tables/t.bin.lock"));
  EXPECT_THAT(refusal([&] { OutputLock::file(table); }), HasSubstr("is in use by another spinfin"));
  const OutputLock other = OutputLock::file(dir.path() / "tables/u.bin");  // another file: its own lock
}

TEST(OutputLock, UnusablePathsAreOutputErrorsNamingTheOption) {
  TempDir dir("lock-bad");
  write_text(dir.path() / "file", "x");
  EXPECT_THAT(refusal([&] { OutputLock::folder(""); }), HasSubstr("--out: empty path"));
  EXPECT_THAT(refusal([&] { OutputLock::folder(dir.path() / "file"); }), HasSubstr("exists and is not a folder"));
  EXPECT_THAT(refusal([&] { OutputLock::folder("/proc/spinfin-x"); }), HasSubstr("--out /proc/spinfin-x: cannot create the folder"));
  // /proc/self is a folder nobody may create files in, root included (a read-only folder).
  EXPECT_THAT(refusal([&] { OutputLock::folder("/proc/self"); }), HasSubstr("cannot create the lock file"));
  EXPECT_THAT(refusal([&] { OutputLock::file(dir.path()); }), HasSubstr("is a folder, not a file"));
}

TEST(OutputLock, ALockFileThatIsALinkIsRefusedAndItsTargetKept) {
  // The lock's record (pid, command, start) was written through a planted link (issue 25).
  TempDir dir("lock-link");
  write_text(dir.path() / "outside.txt", "precious");
  fs::create_directories(dir.path() / "out");
  fs::create_symlink(dir.path() / "outside.txt", dir.path() / "out" / studies::kLockFile);
  EXPECT_THAT(refusal([&] { OutputLock::folder(dir.path() / "out"); }), HasSubstr("is a symbolic link"));
  fs::create_symlink(dir.path() / "outside.txt", dir.path() / "t.bin.lock");
  EXPECT_THAT(refusal([&] { OutputLock::file(dir.path() / "t.bin"); }), HasSubstr("is a symbolic link"));
  EXPECT_EQ(slurp(dir.path() / "outside.txt"), "precious");
}

TEST(OutputLock, AFolderHoldingALinkIsRefusedButTheFolderMayBeALink) {
  TempDir dir("lock-folder-link");
  write_text(dir.path() / "outside.csv", "precious");
  fs::create_directories(dir.path() / "out");
  fs::create_symlink(dir.path() / "outside.csv", dir.path() / "out/results.csv");
  EXPECT_THAT(refusal([&] { OutputLock::folder(dir.path() / "out"); }),
              HasSubstr((dir.path() / "out/results.csv").string() + " is a symbolic link"));
  // The user's own choice: --out is a link to an empty folder.
  fs::create_directories(dir.path() / "real");
  fs::create_directory_symlink(dir.path() / "real", dir.path() / "alias");
  EXPECT_NO_THROW(OutputLock::folder(dir.path() / "alias"));
  // A file output that is a link is refused too.
  fs::create_symlink(dir.path() / "outside.csv", dir.path() / "table.bin");
  EXPECT_THAT(refusal([&] { OutputLock::file(dir.path() / "table.bin"); }), HasSubstr("is a symbolic link"));
  EXPECT_EQ(slurp(dir.path() / "outside.csv"), "precious");
}

TEST(OutputLock, LockingAFolderRemovesTheTemporariesOfKilledRuns) {
  TempDir dir("lock-stale");
  write_text(dir.path() / "trajectory.csv.999999999.0123456789abcdef.tmp", "rows of a killed fly");
  write_text(dir.path() / "summary.json", "{}");
  { const OutputLock lock = OutputLock::folder(dir.path()); }
  EXPECT_FALSE(fs::exists(dir.path() / "trajectory.csv.999999999.0123456789abcdef.tmp"));
  EXPECT_TRUE(fs::exists(dir.path() / "summary.json"));
  write_text(dir.path() / "t.bin.999999999.tmp", "a killed table build");
  write_text(dir.path() / "u.bin.999999999.tmp", "another file's");
  { const OutputLock lock = OutputLock::file(dir.path() / "t.bin"); }
  EXPECT_FALSE(fs::exists(dir.path() / "t.bin.999999999.tmp"));
  EXPECT_TRUE(fs::exists(dir.path() / "u.bin.999999999.tmp"));
}

TEST(OutputLock, ScratchFilesDoNotCountAsResults) {
  TempDir dir("lock-scratch");
  EXPECT_TRUE(studies::holds_no_results(dir.path() / "missing"));
  write_text(dir.path() / studies::kLockFile, "pid 1\n");
  write_text(dir.path() / "results.csv.4242.tmp", "sample,x\n0,1");
  write_text(dir.path() / "study.json.tmp", "{");  // the name an older spinfin used
  EXPECT_TRUE(studies::holds_no_results(dir.path()));
  write_text(dir.path() / "notes.txt", "mine");
  EXPECT_FALSE(studies::holds_no_results(dir.path()));
  EXPECT_FALSE(studies::holds_no_results(dir.path() / "notes.txt"));  // a file is not an empty folder
}

}  // namespace
}  // namespace spinfin::test
