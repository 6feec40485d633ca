#include "studies/output/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <system_error>

#include "engine/core/atomic_file.hpp"

namespace spinfin::studies {

namespace fs = std::filesystem;

namespace {

// "spinfin study s.json --out d" from /proc/self/cmdline (arguments are NUL-separated).
std::string own_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && text.back() == '\0') text.pop_back();
  for (char& c : text)
    if (c == '\0' || c == '\n') c = ' ';
  if (const auto slash = text.find_last_of('/', text.find(' ')); slash != std::string::npos) text.erase(0, slash + 1);
  constexpr std::size_t kMax = 300;
  if (text.size() > kMax) text = text.substr(0, kMax) + "...";
  return text;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buf;
}

// The holder's record, as one clause: "pid 12 (spinfin study ...), started 2026-...".
std::string read_holder(int fd) {
  char buf[512];
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return "a process that has not written its name yet";
  std::istringstream in(std::string(buf, static_cast<std::size_t>(n)));
  std::string pid, command, started, line;
  while (std::getline(in, line)) {
    if (line.rfind("pid ", 0) == 0) pid = line.substr(4);
    if (line.rfind("command ", 0) == 0) command = line.substr(8);
    if (line.rfind("started ", 0) == 0) started = line.substr(8);
  }
  return "pid " + pid + " (" + command + "), started " + started;
}

bool same_file(int fd, const fs::path& path) {
  struct stat a{}, b{};
  return ::fstat(fd, &a) == 0 && ::stat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

}  // namespace

OutputLock OutputLock::acquire(const fs::path& lock_file, const std::string& what) {
  // A holder removes its lock file when it finishes; if that happens between our open and our
  // flock we hold a lock on a file nobody else will open, so check and retry on the new one.
  for (int attempt = 0; attempt < 100; ++attempt) {
    // O_NOFOLLOW: a lock file that is a link would have its target's content replaced below.
    const int fd = ::open(lock_file.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0 && errno == ELOOP)
      throw OutputDirError(what + ": the lock file " + lock_file.string() +
                           " is a symbolic link; spinfin does not write through links: remove it");
    if (fd < 0)
      throw OutputDirError(what + ": cannot create the lock file " + lock_file.string() + ": " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::string holder = error == EWOULDBLOCK ? read_holder(fd) : "";
      ::close(fd);
      if (error == EWOULDBLOCK)
        throw OutputDirError(what + " is in use by another spinfin: " + holder +
                             "; wait for it to finish or choose another output");
      throw OutputDirError(what + ": cannot lock " + lock_file.string() + ": " + std::strerror(error));
    }
    if (!same_file(fd, lock_file)) {
      ::close(fd);
      continue;
    }
    const std::string record = "pid " + std::to_string(::getpid()) + "\ncommand " + own_command_line() +
                               "\nstarted " + utc_now() + "\n";
    // The record is informative only: a failure to write it does not stop the run.
    const bool recorded = ::ftruncate(fd, 0) == 0 && ::pwrite(fd, record.data(), record.size(), 0) > 0;
    (void)recorded;
    return OutputLock(lock_file, fd);
  }
  throw OutputDirError(what + ": the lock file " + lock_file.string() + " keeps being replaced");
}

OutputLock OutputLock::folder(const fs::path& dir, const std::string& option) {
  if (dir.empty()) throw OutputDirError(option + ": empty path; give an output folder");
  const std::string what = option + " " + dir.string();
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) throw OutputDirError(what + " exists and is not a folder");
  fs::create_directories(dir, ec);
  if (ec) throw OutputDirError(what + ": cannot create the folder: " + ec.message());
  OutputLock lock = acquire(dir / kLockFile, what);
  // The folder itself may be a link (the user's choice); nothing in it may be: every output in
  // it is written by name, and a planted link would carry the write outside (issue 25).
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_symlink(ec) && !is_temporary_name(it->path().filename()))
      throw OutputDirError(what + ": " + it->path().string() +
                           " is a symbolic link; spinfin does not write through links into an output folder: remove "
                           "it or choose another folder");
  remove_stale_temporaries(dir);  // of killed runs: the lock says no other writer is at work here
  return lock;
}

OutputLock OutputLock::file(const fs::path& file, const std::string& option) {
  if (file.empty() || !file.has_filename()) throw OutputDirError(option + " '" + file.string() + "': not a file name");
  const std::string what = option + " " + file.string();
  std::error_code ec;
  if (fs::is_symlink(file, ec))
    throw OutputDirError(what + " is a symbolic link; spinfin does not write through links: remove it or choose another file");
  if (fs::is_directory(file, ec)) throw OutputDirError(what + " is a folder, not a file");
  const fs::path parent = file.parent_path();
  if (!parent.empty()) {
    fs::create_directories(parent, ec);
    if (ec) throw OutputDirError(what + ": cannot create the folder " + parent.string() + ": " + ec.message());
  }
  // The file is replaced by a rename in its folder: a folder or an existing file that cannot be
  // written (read-only file system, immutable) is said now, before any expensive work.
  const fs::path folder = parent.empty() ? fs::path(".") : parent;
  if (::access(folder.c_str(), W_OK) != 0)
    throw OutputDirError(what + ": the folder " + folder.string() + " is not writable: " + std::strerror(errno));
  if (fs::exists(file, ec) && ::access(file.c_str(), W_OK) != 0)
    throw OutputDirError(what + " is not writable: " + std::strerror(errno));
  OutputLock lock = acquire(file.string() + ".lock", what);
  remove_stale_temporaries(folder, file.filename().string() + ".");
  return lock;
}

OutputLock::OutputLock(OutputLock&& other) noexcept : path_(std::move(other.path_)), fd_(other.fd_) { other.fd_ = -1; }

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still holding it: see acquire()
  ::close(fd_);
}

std::optional<std::string> OutputLock::holder_of_folder(const fs::path& dir) {
  const int fd = ::open((dir / kLockFile).c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::optional<std::string> holder;
  if (::flock(fd, LOCK_SH | LOCK_NB) != 0) holder = read_holder(fd);
  ::close(fd);
  return holder;
}

bool is_scratch_file(const fs::path& name) {
  return name.filename() == kLockFile || is_temporary_name(name.filename());
}

bool holds_no_results(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return true;
  if (!fs::is_directory(dir, ec)) return false;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (!is_scratch_file(entry.path())) return false;
  return !ec;
}

}  // namespace spinfin::studies
