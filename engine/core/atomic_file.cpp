#include "engine/core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace spinfin {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kBufferBytes = 1 << 16;

[[noreturn]] void fail(const fs::path& path, int error) {
  throw WriteError("cannot write " + path.string() + ": " + std::strerror(error));
}

}  // namespace

AtomicFile::AtomicFile(fs::path target)
    : target_(std::move(target)), tmp_(target_.string() + "." + std::to_string(::getpid()) + ".tmp") {
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(target_, errno);
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(tmp_.c_str());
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

}  // namespace spinfin
