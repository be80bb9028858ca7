#include "app/study/progress_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace jamsim::study {

namespace {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string clock_text(double seconds) {
  const auto s = static_cast<long long>(std::llround(std::max(0.0, seconds)));
  char buf[48];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%lld:%02lld", s / 60, s % 60);
  return buf;
}

}  // namespace

ProgressLine::ProgressLine(int fd, bool enabled, std::int64_t total, std::int64_t already,
                           Clock clock)
    : fd_(fd),
      enabled_(enabled),
      total_(total),
      already_(already),
      clock_(clock ? std::move(clock) : Clock(steady_seconds)),
      start_(clock_()),
      done_(already) {}

bool ProgressLine::wanted(int fd, bool quiet) {
  return !quiet && ::isatty(fd) == 1;
}

std::string ProgressLine::render(std::int64_t done, std::int64_t total, std::int64_t failed,
                                 double elapsed, std::optional<double> left) {
  std::string line = "runs " + std::to_string(done) + "/" + std::to_string(total) + ", " +
                     std::to_string(failed) + " failed, " + clock_text(elapsed) + " elapsed";
  if (left) line += ", about " + clock_text(*left) + " left";
  return line;
}

void ProgressLine::update(std::int64_t done, std::int64_t failed) {
  done_ = done;
  failed_ = failed;
  if (!enabled_) return;
  const double now = clock_();
  if (last_ && now - *last_ < 1.0) return;
  last_ = now;
  draw();
}

void ProgressLine::finish() {
  if (!enabled_ || !last_) return;
  draw();
  const char nl = '\n';
  [[maybe_unused]] const ssize_t n = ::write(fd_, &nl, 1);
}

void ProgressLine::draw() {
  const double elapsed = clock_() - start_;
  const std::int64_t here = done_ - already_;
  std::optional<double> left;
  if (here > 0) left = elapsed / static_cast<double>(here) * static_cast<double>(total_ - done_);
  // Carriage return, the line, then erase what a longer previous line left to its right.
  std::string text = "\r";  // appended: "..." + std::string&& trips gcc 12's -Wrestrict
  text += render(done_, total_, failed_, elapsed, left);
  text += "\x1b[K";
  [[maybe_unused]] const ssize_t n = ::write(fd_, text.data(), text.size());
}

}  // namespace jamsim::study
