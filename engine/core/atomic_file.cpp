#include "engine/core/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <system_error>

namespace spinfin {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kBufferBytes = 1 << 16;

[[noreturn]] void fail(const fs::path& path, int error) {
  throw WriteError("cannot write " + path.string() + ": " + std::strerror(error));
}

// 64 random bits as 16 hex digits: a temporary name nobody can predict and plant a link at.
std::string random_hex() {
  std::uint64_t bits = 0;
  if (::getrandom(&bits, sizeof bits, 0) != static_cast<ssize_t>(sizeof bits)) {
    // Without the kernel's generator (never seen on Linux >= 3.17) the name is still unique per
    // process and attempt; O_EXCL keeps it safe, only guessable.
    static std::uint64_t counter = 0;
    bits = (static_cast<std::uint64_t>(::getpid()) << 32) ^ ++counter ^ reinterpret_cast<std::uintptr_t>(&bits);
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(bits));
  return text;
}

bool is_link(const fs::path& path) {
  struct stat st{};
  return ::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode);
}

// The writer's pid in NAME.<pid>.<random>.tmp or NAME.<pid>.tmp, or 0 when the name has none.
pid_t pid_in_temporary_name(const std::string& name) {
  std::string_view stem(name);
  stem.remove_suffix(4);  // ".tmp"
  for (int field = 0; field < 2; ++field) {
    const std::size_t dot = stem.rfind('.');
    if (dot == std::string_view::npos) return 0;
    const std::string_view token = stem.substr(dot + 1);
    long pid = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), pid);
    if (ec == std::errc() && end == token.data() + token.size() && pid > 0 && token.size() <= 10)
      return static_cast<pid_t>(pid);
    stem = stem.substr(0, dot);  // the random part (16 hex digits): the pid is the field before it
  }
  return 0;
}

}  // namespace

void refuse_symlink(const fs::path& path, const std::string& what) {
  if (!is_link(path)) return;
  throw UnsafeOutputPath((what.empty() ? path.string() : what) +
                         " is a symbolic link; spinfin does not write through links into its outputs: remove the link "
                         "or choose another output");
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  refuse_symlink(target_);
  // O_EXCL | O_NOFOLLOW: a name somebody planted (a file or a link) is never opened; another
  // random name is tried instead.
  for (int attempt = 0; fd_ < 0; ++attempt) {
    tmp_ = target_.string() + "." + std::to_string(::getpid()) + "." + random_hex() + ".tmp";
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ < 0 && (errno != EEXIST || attempt >= 16)) {
      const int error = errno;
      tmp_.clear();
      fail(target_, error);
    }
  }
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !tmp_.empty()) ::unlink(tmp_.c_str());
}

void AtomicFile::write_all(std::string_view text) {
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(target_, errno);
    done += static_cast<std::size_t>(n);
  }
}

void AtomicFile::flush_buffer() {
  write_all(buffer_);
  buffer_.clear();
}

void AtomicFile::write(std::string_view text) {
  if (fd_ < 0) throw std::logic_error("AtomicFile::write after finish");
  if (buffer_.size() + text.size() < kBufferBytes) {
    buffer_.append(text);
    return;
  }
  // A large piece goes to the file as it is, not copied through the buffer first.
  flush_buffer();
  write_all(text);
}

void AtomicFile::finish() {
  if (fd_ < 0) return;
  flush_buffer();
  // With delayed allocation a full disk may be reported only by fsync or close.
  if (::fsync(fd_) != 0) fail(target_, errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(target_, errno);
}

void AtomicFile::commit() {
  finish();
  // A link planted at the target while we wrote: rename would replace the link itself (nothing
  // outside is written), but the output is refused all the same, as at the start.
  refuse_symlink(target_);
  if (std::rename(tmp_.c_str(), target_.c_str()) != 0) fail(target_, errno);
  committed_ = true;
}

void write_files_atomically(const std::vector<std::pair<fs::path, std::string>>& files) {
  std::vector<std::unique_ptr<AtomicFile>> staged;
  for (const auto& [path, text] : files) {
    staged.push_back(std::make_unique<AtomicFile>(path));
    staged.back()->write(text);
    staged.back()->finish();
  }
  for (auto& f : staged) f->commit();
}

void write_file_atomically(const fs::path& path, std::string_view text) {
  AtomicFile f(path);
  f.write(text);
  f.commit();
}

bool is_temporary_name(const fs::path& name) { return name.extension() == ".tmp"; }

std::size_t remove_stale_temporaries(const fs::path& dir, const std::string& prefix) {
  std::size_t removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!is_temporary_name(name) || name.compare(0, prefix.size(), prefix) != 0) continue;
    const pid_t pid = pid_in_temporary_name(name);
    const bool owner_alive = pid > 0 && (pid == ::getpid() || ::kill(pid, 0) == 0 || errno == EPERM);
    if (owner_alive) continue;
    if (::unlink(it->path().c_str()) == 0) ++removed;
  }
  return removed;
}

}  // namespace spinfin
