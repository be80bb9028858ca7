#include "app/study/results_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace jamsim::study {

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& path) {
  throw std::runtime_error("cannot " + what + " " + path + ": " + std::strerror(errno));
}

int open_append(const std::string& path, int extra_flags) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC | extra_flags, 0644);
  if (fd < 0) fail("open", path);
  return fd;
}

}  // namespace

ResultsWriter ResultsWriter::create(const std::string& path, const ResultsLayout& layout) {
  ResultsWriter out(path, open_append(path, O_CREAT | O_TRUNC));
  out.write(header_line(layout));
  return out;
}

ResultsWriter ResultsWriter::append(const std::string& path, std::int64_t keep_bytes) {
  ResultsWriter out(path, open_append(path, 0));
  if (::ftruncate(out.fd_, static_cast<off_t>(keep_bytes)) != 0) fail("truncate", path);
  return out;
}

ResultsWriter::ResultsWriter(ResultsWriter&& other) noexcept
    : path_(std::move(other.path_)), fd_(other.fd_) {
  other.fd_ = -1;
}

ResultsWriter::~ResultsWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsWriter::write(std::string_view line) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ < 0) throw std::logic_error("ResultsWriter::write after close");
  // One call writes the row on a regular file; the loop only matters when the disk fills (then
  // the next call reports the error) or a signal interrupts the call.
  while (!line.empty()) {
    const ssize_t n = ::write(fd_, line.data(), line.size());
    if (n < 0 && errno == EINTR) continue;
    if (n == 0) errno = EIO;
    if (n <= 0) fail("write", path_);
    line.remove_prefix(static_cast<std::size_t>(n));
  }
}

void ResultsWriter::close() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("close", path_);
}

}  // namespace jamsim::study
