// Where trace and series lines go. A file writer hands each line, newline included, to the
// kernel in one write(2) and keeps no buffer, so a kill loses nothing written and leaves whole
// lines (Linux may cut a write that crosses a page when the writer is killed: the trace readers
// report such a last line). Tests hand the recorder an in-memory writer instead.
#pragma once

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
  explicit FileLineWriter(const std::string& path);
  FileLineWriter(const FileLineWriter&) = delete;
  FileLineWriter& operator=(const FileLineWriter&) = delete;
  ~FileLineWriter() override;

  // Never throws (it runs inside the kernel's loop): the run goes on, and close() reports the
  // first failure.
  void write_line(std::string_view line) override;

  // Closes the file, once. Empty when every line was written, else "PATH: cannot write: why".
  std::string close();

 private:
  void fail(int code);

  std::string path_;
  int fd_;
  bool owned_;
  std::string line_;  // the line and its newline, for one write
  std::string error_;
};

class MemoryLineWriter final : public LineWriter {
 public:
  void write_line(std::string_view line) override { lines.emplace_back(line); }
  std::vector<std::string> lines;
};

}  // namespace jamsim
