#include "app/trace/line_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace jamsim {

FileLineWriter::FileLineWriter(const std::string& path)
    : path_(path == "-" ? "standard output" : path),
      fd_(path == "-" ? STDOUT_FILENO
                      : ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666)),
      owned_(path != "-") {
  if (fd_ < 0)
    throw std::runtime_error("cannot open " + path + " for writing: " + std::strerror(errno));
}

FileLineWriter::~FileLineWriter() {
  (void)close();
}

void FileLineWriter::write_line(std::string_view line) {
  if (!error_.empty() || fd_ < 0) return;
  // What the program printed through stdio before must come first on standard output.
  if (!owned_ && std::fflush(stdout) != 0) {
    fail(errno);
    return;
  }
  line_.assign(line);
  line_ += '\n';
  const char* p = line_.data();
  std::size_t left = line_.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      fail(n < 0 ? errno : EIO);
      return;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

std::string FileLineWriter::close() {
  if (owned_ && fd_ >= 0) {
    // Some file systems report a failed write only here.
    if (::close(fd_) != 0 && error_.empty()) fail(errno);
    fd_ = -1;
  }
  return error_;
}

void FileLineWriter::fail(int code) {
  error_ = path_ + ": cannot write: " + std::strerror(code);
}

}  // namespace jamsim
