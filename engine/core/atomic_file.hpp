#pragma once
// Files that are replaced whole or not at all. The new contents go to a temporary file beside
// the target (NAME.<pid>.tmp), are flushed to disk (fsync) and checked, and only then renamed
// over the target, so a reader, a crash or a full disk never leaves a half-written file: the
// target holds its earlier contents or the new ones. On failure the temporary file is removed
// and WriteError says "cannot write PATH: <reason>" (e.g. "No space left on device").
// A stale NAME.*.tmp left by a killed process is ignored (and never read).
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

}  // namespace spinfin
