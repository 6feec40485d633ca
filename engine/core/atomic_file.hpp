#pragma once
// Files that are replaced whole or not at all. The new contents go to a temporary file beside
// the target (NAME.<pid>.<random>.tmp, created exclusively: never a file or link that was already
// there), are flushed to disk (fsync) and checked, and only then renamed over the target, so a
// reader, a crash or a full disk never leaves a half-written file: the target holds its earlier
// contents or the new ones. On failure the temporary file is removed and WriteError says "cannot
// write PATH: <reason>" (e.g. "No space left on device").
//
// No write follows a symbolic link it did not create: a target that is a link is refused
// (UnsafeOutputPath, before anything is written). A stale NAME.<pid>.*.tmp left by a killed
// process is never read; remove_stale_temporaries() deletes those of processes that are gone.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace spinfin {

// An output file could not be written (disk full, read-only, ...): not the user's input, so the
// command line exits 1 with this one line.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output name that may not be written: a symbolic link (writing would change the file it
// points to, perhaps outside the output folder). The user's to mend, so the command line exits 2.
class UnsafeOutputPath : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Throws UnsafeOutputPath when `path` is a symbolic link (lstat: the link itself, not its
// target). `what` names it in the message ("--out x/summary.json"); default the path.
void refuse_symlink(const std::filesystem::path& path, const std::string& what = "");

// One file written in pieces (e.g. streamed rows), then committed.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);  // opens the temporary file
  ~AtomicFile();                                      // removes it unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view text);
  void finish();  // flush to disk, close and check; after it only commit()
  void commit();  // finish() if not done, then rename over the target

 private:
  void flush_buffer();
  void write_all(std::string_view text);  // to the file, retrying short writes
  std::filesystem::path target_, tmp_;
  std::string buffer_;
  int fd_ = -1;
  bool committed_ = false;
};

void write_file_atomically(const std::filesystem::path& path, std::string_view text);

// Several files replaced together: every one is written and checked before the first rename, so
// a write error leaves all of them as they were.
void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

// True for the names AtomicFile (or an older spinfin) leaves behind when killed: "*.tmp".
bool is_temporary_name(const std::filesystem::path& name);

// Removes from folder `dir` the temporary files (is_temporary_name) whose name starts with
// `prefix` (all when empty) and that no running process owns: the writer's pid in the name
// (NAME.<pid>[.<random>].tmp) is not alive, or the name carries no pid (an older spinfin's
// NAME.tmp). A link is removed as a link. Returns how many were removed; errors are ignored
// (the next run tries again).
std::size_t remove_stale_temporaries(const std::filesystem::path& dir, const std::string& prefix = "");

}  // namespace spinfin
