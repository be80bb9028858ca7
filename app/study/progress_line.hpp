// The progress line of a study on a terminal (docs/studies.md, "Running"): runs done / N, how many
// failed, the time elapsed and an estimate of the time left, rewritten in place at most once a
// second; nothing at all when the output is not a terminal or the line is not wanted (-q).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace jamsim::study {

class ProgressLine {
 public:
  using Clock = std::function<double()>;  // seconds, monotonic

  // `already` runs were done before (resumed rows): the estimate uses only this session's pace.
  ProgressLine(int fd, bool enabled, std::int64_t total, std::int64_t already, Clock clock = {});
  // Whether a progress line belongs on fd: a terminal, and not quiet.
  static bool wanted(int fd, bool quiet);

  // Throttled: draws when a second has passed since the last line (or on the first call).
  void update(std::int64_t done, std::int64_t failed);
  // Draws the last state and ends the line, if a line was drawn.
  void finish();

  static std::string render(std::int64_t done, std::int64_t total, std::int64_t failed,
                            double elapsed, std::optional<double> left);

 private:
  void draw();
  int fd_;
  bool enabled_;
  std::int64_t total_, already_;
  Clock clock_;
  double start_ = 0;
  std::optional<double> last_;
  std::int64_t done_ = 0, failed_ = 0;
};

}  // namespace jamsim::study
