#include "studies/run/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <string>

namespace spinfin::studies {

std::string clock_text(double seconds) {
  if (!(seconds >= 0) || seconds > 1e7) return "--:--";
  const auto s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

StreamProgress::StreamProgress(std::FILE* out, bool terminal, std::chrono::milliseconds period, bool outcomes)
    : out_(out), terminal_(terminal), period_(period), outcomes_(outcomes) {}

void StreamProgress::start(std::uint64_t total, std::uint64_t done) {
  total_ = total, resumed_ = done;
  started_ = last_ = std::chrono::steady_clock::now();
  next_tenth_ = done + total / 10;
  if (done > 0) std::fprintf(out_, "resuming: %llu of %llu rows already done\n", static_cast<unsigned long long>(done),
                             static_cast<unsigned long long>(total));
}

void StreamProgress::update(std::uint64_t done, std::uint64_t failed) {
  const auto now = std::chrono::steady_clock::now();
  if (terminal_) {
    if (now - last_ < std::min<std::chrono::milliseconds>(period_, std::chrono::milliseconds(100))) return;
  } else if (now - last_ < period_ && (done < next_tenth_ || now - last_ < std::chrono::seconds(1))) {
    return;  // every `period`, or at each 10% but never more than once a second
  }
  while (next_tenth_ <= done && total_ > 0) next_tenth_ += std::max<std::uint64_t>(total_ / 10, 1);
  last_ = now;
  print(done, failed, false);
}

void StreamProgress::finish(std::uint64_t done, std::uint64_t failed) { print(done, failed, true); }

void StreamProgress::print(std::uint64_t done, std::uint64_t failed, bool final_line) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done - resumed_) / elapsed : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : -1.0;
  const double fraction = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  const auto ull = [](std::uint64_t x) { return static_cast<unsigned long long>(x); };
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(kWidth - filled), '.');
    std::fprintf(out_, "\r[%s] %3d%%  %llu/%llu  %.0f/s  %s %s  %s %llu ", bar.c_str(),
                 static_cast<int>(fraction * 100), ull(done), ull(total_), rate, final_line ? "took" : "ETA",
                 clock_text(final_line ? elapsed : eta).c_str(), outcomes_ ? "outside the model" : "not ok", ull(failed));
    if (final_line) std::fputc('\n', out_);
  } else {
    std::fprintf(out_, "%s %llu/%llu rows (%d%%), %.1f/s, %s %s, %llu %s\n", final_line ? "done:" : "progress:",
                 ull(done), ull(total_), static_cast<int>(fraction * 100), rate, final_line ? "took" : "ETA",
                 clock_text(final_line ? elapsed : eta).c_str(), ull(failed),
                 outcomes_ ? "outcomes decided outside the model" : "not ok");
  }
  std::fflush(out_);
}

std::unique_ptr<ProgressSink> make_stderr_progress(bool quiet, bool outcomes) {
  if (quiet) return std::make_unique<NullProgress>();
  return std::make_unique<StreamProgress>(stderr, ::isatty(STDERR_FILENO) == 1, std::chrono::seconds(5), outcomes);
}

}  // namespace spinfin::studies
