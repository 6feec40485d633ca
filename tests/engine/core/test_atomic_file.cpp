// engine/core/atomic_file.hpp: a file is replaced whole or not at all, and files written
// together are all kept as they were when one of them cannot be written.
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/core/atomic_file.hpp"
#include "tests/studies/study_test_support.hpp"

namespace spinfin::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(AtomicFile, ReplacesTheTargetAndLeavesNoTemporaryFile) {
  TempDir dir("atomic-replace");
  write_text(dir.path() / "a.txt", "old");
  write_file_atomically(dir.path() / "a.txt", "new contents");
  EXPECT_EQ(slurp(dir.path() / "a.txt"), "new contents");
  // Small pieces through the 64 KiB buffer, pieces larger than it straight to the file (after
  // what is buffered): every piece distinct, so any reordering or loss changes the bytes.
  AtomicFile streamed(dir.path() / "b.txt");
  std::string expected;
  for (int i = 0; i < 20000; ++i) {
    const std::string piece = i % 5000 == 4999 ? std::string(70000, static_cast<char>('a' + i / 5000)) + "\n"
                                               : std::to_string(i) + ",";
    streamed.write(piece);
    expected += piece;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "b.txt"));  // nothing visible before commit
  streamed.commit();
  EXPECT_EQ(slurp(dir.path() / "b.txt"), expected);
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"a.txt", "b.txt"}));
}

TEST(AtomicFile, AnUncommittedFileLeavesTheTargetAsItWas) {
  TempDir dir("atomic-abandon");
  write_text(dir.path() / "a.txt", "old");
  {
    AtomicFile f(dir.path() / "a.txt");
    f.write("half of the new");
  }  // e.g. an exception before commit
  EXPECT_EQ(slurp(dir.path() / "a.txt"), "old");
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, FilesWrittenTogetherAreAllKeptWhenOneFails) {
  TempDir dir("atomic-together");
  write_text(dir.path() / "trajectory.csv", "old rows");
  // The second target's folder does not exist: its temporary file cannot be created.
  const fs::path bad = dir.path() / "missing/summary.json";
  try {
    write_files_atomically({{dir.path() / "trajectory.csv", "new rows"}, {bad, "{}"}});
    ADD_FAILURE() << "no WriteError";
  } catch (const WriteError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("cannot write " + bad.string() + ": No such file or directory"));
  }
  EXPECT_EQ(slurp(dir.path() / "trajectory.csv"), "old rows");
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"trajectory.csv"});
}

TEST(AtomicFile, ATargetThatIsALinkIsRefusedAndWhatItPointsToIsKept) {
  TempDir dir("atomic-link");
  write_text(dir.path() / "outside.txt", "precious");
  fs::create_symlink(dir.path() / "outside.txt", dir.path() / "summary.json");
  try {
    write_file_atomically(dir.path() / "summary.json", "{}");
    ADD_FAILURE() << "no UnsafeOutputPath";
  } catch (const UnsafeOutputPath& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr((dir.path() / "summary.json").string() + " is a symbolic link"));
  }
  EXPECT_EQ(slurp(dir.path() / "outside.txt"), "precious");
  EXPECT_TRUE(fs::is_symlink(dir.path() / "summary.json"));
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"outside.txt", "summary.json"}));  // no temporary left
}

TEST(AtomicFile, LinksPlantedAtTheOldTemporaryNamesAreNeverWrittenThrough) {
  // An older spinfin wrote NAME.<pid>.tmp with O_TRUNC: a link planted at the next pid's name
  // received the file. Now the name carries 64 random bits and is created exclusively: the
  // planted links (at every name a guess could reach) stay links to an unchanged file.
  TempDir dir("atomic-planted");
  write_text(dir.path() / "outside.txt", "precious");
  fs::create_symlink(dir.path() / "outside.txt", dir.path() / ("a.csv." + std::to_string(::getpid()) + ".tmp"));
  fs::create_symlink(dir.path() / "outside.txt", dir.path() / "a.csv.tmp");
  write_file_atomically(dir.path() / "a.csv", "rows");
  EXPECT_EQ(slurp(dir.path() / "a.csv"), "rows");
  EXPECT_FALSE(fs::is_symlink(dir.path() / "a.csv"));
  EXPECT_EQ(slurp(dir.path() / "outside.txt"), "precious");
}

TEST(AtomicFile, TemporaryNamesAreUnpredictable) {
  // Two files written in a row by one process get different temporary names: seen while open.
  TempDir dir("atomic-names");
  AtomicFile a(dir.path() / "x.csv"), b(dir.path() / "x.csv");
  const auto names = names_in(dir.path());
  ASSERT_EQ(names.size(), 2u);
  EXPECT_NE(names[0], names[1]);
  for (const auto& n : names) {
    EXPECT_THAT(n, ::testing::StartsWith("x.csv." + std::to_string(::getpid()) + "."));
    EXPECT_EQ(n.size(), std::string("x.csv.").size() + std::to_string(::getpid()).size() + 1 + 16 + 4) << n;
  }
}

TEST(AtomicFile, StaleTemporariesOfDeadWritersAreRemovedLiveOnesKept) {
  TempDir dir("atomic-stale");
  // A pid that is surely gone: a child that has exited and been reaped.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  const std::string dead = std::to_string(child), alive = std::to_string(::getppid());
  write_text(dir.path() / ("trajectory.csv." + dead + ".0123456789abcdef.tmp"), "38 MB of rows");
  write_text(dir.path() / ("results.csv." + dead + ".tmp"), "an older spinfin's name");
  write_text(dir.path() / "study.json.tmp", "no pid at all");
  write_text(dir.path() / ("summary.json." + alive + ".fedcba9876543210.tmp"), "a writer at work");
  write_text(dir.path() / ("summary.json." + std::to_string(::getpid()) + ".00000000000000ff.tmp"), "ours");
  write_text(dir.path() / "results.csv", "kept");
  EXPECT_EQ(remove_stale_temporaries(dir.path()), 3u);
  std::vector<std::string> kept{"results.csv", "summary.json." + std::to_string(::getpid()) + ".00000000000000ff.tmp",
                                "summary.json." + alive + ".fedcba9876543210.tmp"};
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(names_in(dir.path()), kept);
  // With a prefix only that file's temporaries are looked at.
  write_text(dir.path() / ("a.bin." + dead + ".tmp"), "x");
  write_text(dir.path() / ("b.bin." + dead + ".tmp"), "x");
  EXPECT_EQ(remove_stale_temporaries(dir.path(), "a.bin."), 1u);
  EXPECT_TRUE(fs::exists(dir.path() / ("b.bin." + dead + ".tmp")));
}

TEST(AtomicFile, TemporaryNamesAreRecognised) {
  EXPECT_TRUE(is_temporary_name("results.csv.123.tmp"));
  EXPECT_TRUE(is_temporary_name("study.json.tmp"));
  EXPECT_FALSE(is_temporary_name("results.csv"));
}

}  // namespace
}  // namespace spinfin::test
