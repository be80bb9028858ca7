// `jamsim sweep STUDY --merge FILE...` (docs/studies.md, "Shards and merge"): the results files of
// a study's shards into the one results file, byte-identical to the file of the study run whole.
#pragma once

#include <string>
#include <vector>

#include "app/study/manifest.hpp"
#include "app/study/results_scan.hpp"

namespace jamsim::study {

// Merges `files` into `out` (and its manifest). Throws InputError, before writing anything, when
// a file has no manifest or one with another scenario or `set` hash, a header that is not the
// layout's, a torn last row, or a row of a run that another row already holds (duplicates), or
// when some run of the study has no row (gaps: the message names the first missing ids).
// Returns the statuses of the merged file's rows.
RowCounts merge_results(const std::vector<std::string>& files, const ResultsLayout& layout,
                        const StudyIdentity& study, const RunSource& source,
                        const std::string& out);

}  // namespace jamsim::study
