// The columns of a study's results file and one run's row (docs/studies.md, "The results
// file"): the header, and each row as one physical line, so a row is written whole and a torn
// last line is recognised by its missing newline.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/study/run_point.hpp"

namespace jamsim::study {

struct ResultsLayout {
  std::vector<std::string> axes;     // the axis keys, in the order of RunPoint::axes
  std::vector<std::string> random;   // the random keys, in the order of RunPoint::drawn
  std::vector<std::string> metrics;  // the metric columns, in order
  bool timings = false;              // a last column wall_seconds (--timings)

  friend bool operator==(const ResultsLayout&, const ResultsLayout&) = default;
};

enum class RunStatus { ok, invalid, failed };

std::string_view status_name(RunStatus status);
std::optional<RunStatus> parse_status(std::string_view text);

struct RunResult {
  RunStatus status = RunStatus::ok;
  std::string error;  // empty when ok
  std::vector<std::string>
      metrics;  // formatted, aligned with ResultsLayout::metrics; "" = missing;
                // fewer than the layout's are padded with missing values
  std::optional<double> wall_seconds;  // written only when the layout has timings
};

// The column names, in order: run, replication, seed, axes, random keys, status, error, metrics
// [, wall_seconds].
std::vector<std::string> header_fields(const ResultsLayout& layout);
// The header line, ending in '\n'.
std::string header_line(const ResultsLayout& layout);
// A run's row, ending in '\n'. Throws std::logic_error when the point or the result does not fit
// the layout (a programming error, not an input one).
std::string format_row(const ResultsLayout& layout, const RunPoint& point, const RunResult& result);

// One CSV field as RFC 4180 quotes it (in double quotes when it holds a comma or a quote, quotes
// doubled), with every line break (CR, LF or CRLF) replaced by a space so that a row is always
// one line.
std::string csv_field(std::string_view text);
// The fields of one line (without its newline); nullopt when the line is not valid CSV.
std::optional<std::vector<std::string>> parse_csv_line(std::string_view line);

// Column positions of a row, from the layout.
struct RowColumns {
  std::size_t run = 0, replication = 1, seed = 2;
  std::size_t axes = 3;    // first axis column
  std::size_t random = 0;  // first random column
  std::size_t status = 0, error = 0, metrics = 0;
  std::size_t count = 0;  // fields in a row
};
RowColumns row_columns(const ResultsLayout& layout);

}  // namespace jamsim::study
