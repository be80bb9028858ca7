// Reading results files back (docs/studies.md, "Resume" and "Shards and merge"): each file's
// header must be the layout's; its rows are matched to the study's runs by their point (the axis
// values) and replication, never by the id written in them, so a study that grew since the file
// was written finds its old rows under their new ids. Only an index is kept (where each run's row
// is), never the rows, so memory stays a few bytes per run.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "app/study/results_layout.hpp"
#include "app/study/run_source.hpp"

namespace jamsim::study {

// A row longer than this is refused (the scan's memory stays bounded whatever the file holds).
inline constexpr std::size_t kMaxRowBytes = std::size_t{1} << 20;

struct RowLocation {
  std::int32_t file = -1;  // index into ResultsScan::files; -1: the run has no row
  std::int64_t offset = -1;
  std::int64_t line = 0;  // 1-based, for messages
};

struct ResultsScan {
  struct FileScan {
    std::string path;
    std::int64_t complete_bytes = 0;  // up to the end of the last complete line
    std::int64_t rows = 0;            // complete rows read
    bool torn = false;                // a last line without its newline (dropped)
    bool header = false;              // false: the file was empty or held only a torn header
  };
  std::vector<FileScan> files;
  std::vector<RowLocation> by_id;  // one per run id of the source
  std::int64_t unmatched = 0;      // rows that are no run of the study (dropped)
  std::vector<std::string> notes;  // what the user should hear (a torn line dropped, ...)

  bool has(std::int64_t id) const { return by_id[static_cast<std::size_t>(id)].file >= 0; }
};

enum class TornLine { drop, refuse };

// Reads the files and matches their rows to the runs of `source`. Throws InputError naming the
// file (and the line) when a header differs from the layout's, a row is not valid CSV or has the
// wrong number of fields, two rows are the same run (duplicates, within a file or across files),
// or a row's seed or drawn values differ from the run's (the study's seed or random changed);
// and, with TornLine::refuse, when a file ends in a torn line.
ResultsScan scan_results(const std::vector<std::string>& files, const ResultsLayout& layout,
                         const RunSource& source, TornLine torn);

struct RowCounts {
  std::int64_t ok = 0, invalid = 0, failed = 0;
  std::int64_t rows() const { return ok + invalid + failed; }
};

// Writes the matched rows of the runs that `keep(id)` selects to `path`, sorted by run id, each
// with its current id: under a temporary name, renamed over `path` once complete (a kill leaves
// the old file or the new one, never a mix). Returns the statuses of the rows written. Throws
// std::runtime_error when writing fails.
RowCounts write_sorted(const ResultsScan& scan, const ResultsLayout& layout,
                       const std::string& path, const std::function<bool(std::int64_t)>& keep);

}  // namespace jamsim::study
