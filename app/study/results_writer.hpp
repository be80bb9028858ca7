// Appends rows to a results file as runs finish: each row with one write(2) on a descriptor
// opened O_APPEND, with no buffer in between, so that a row is in the file whole once write
// returns and a kill (even SIGKILL) can only ever lose the row being written, never tear an
// earlier one. Thread-safe.
#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>

#include "app/study/results_layout.hpp"

namespace jamsim::study {

class ResultsWriter {
 public:
  // A new results file (an existing one is truncated) holding the header.
  static ResultsWriter create(const std::string& path, const ResultsLayout& layout);
  // An existing results file cut to its first `keep_bytes` bytes (what a torn last line leaves:
  // ResultsScan::FileScan::complete_bytes), rows appended after them.
  static ResultsWriter append(const std::string& path, std::int64_t keep_bytes);

  ResultsWriter(ResultsWriter&& other) noexcept;
  ResultsWriter& operator=(ResultsWriter&&) = delete;
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;
  ~ResultsWriter();

  // Writes one whole line; throws std::runtime_error naming the file when the write fails.
  void write(std::string_view line);
  // Closes the file; throws when closing reports an error. Idempotent.
  void close();
  const std::string& path() const { return path_; }

 private:
  ResultsWriter(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  std::string path_;
  int fd_ = -1;
  std::mutex mutex_;
};

}  // namespace jamsim::study
