// Where trace and series lines go. A file writer flushes every line, so a crash loses at most the
// line being written; tests hand the recorder an in-memory writer instead.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace jamsim {

class LineWriter {
 public:
  virtual ~LineWriter() = default;
  virtual void write_line(std::string_view line) = 0;
};

class FileLineWriter final : public LineWriter {
 public:
  // "-" is standard output. Throws std::runtime_error when the file cannot be opened.
  explicit FileLineWriter(const std::string& path)
      : file_(path == "-" ? stdout : std::fopen(path.c_str(), "w")), owned_(path != "-") {
    if (file_ == nullptr) throw std::runtime_error("cannot open " + path + " for writing");
  }
  FileLineWriter(const FileLineWriter&) = delete;
  FileLineWriter& operator=(const FileLineWriter&) = delete;
  ~FileLineWriter() override {
    if (owned_) std::fclose(file_);
  }
  void write_line(std::string_view line) override {
    std::fwrite(line.data(), 1, line.size(), file_);
    std::fputc('\n', file_);
    std::fflush(file_);
  }

 private:
  std::FILE* file_;
  bool owned_;
};

class MemoryLineWriter final : public LineWriter {
 public:
  void write_line(std::string_view line) override { lines.emplace_back(line); }
  std::vector<std::string> lines;
};

}  // namespace jamsim
