#include "app/study/merge.hpp"

#include "app/study/input_error_at.hpp"

namespace jamsim::study {

namespace {

void check_no_gaps(const ResultsScan& scan, const std::vector<std::string>& files) {
  constexpr std::size_t kShown = 10;
  std::vector<std::int64_t> missing;
  std::int64_t count = 0;
  for (std::size_t id = 0; id < scan.by_id.size(); ++id) {
    if (scan.by_id[id].file >= 0) continue;
    ++count;
    if (missing.size() < kShown) missing.push_back(static_cast<std::int64_t>(id));
  }
  if (count == 0) return;
  std::string ids;
  for (const std::int64_t id : missing) {
    if (!ids.empty()) ids += ',';
    ids += std::to_string(id);
  }
  if (count > static_cast<std::int64_t>(missing.size())) ids += ",...";
  throw_input_error(files.size() == 1 ? files.front() : "--merge", 0, 0, "",
                    std::to_string(count) + " of the study's " + std::to_string(scan.by_id.size()) +
                        " runs have no row (" + ids +
                        "): a shard is missing or unfinished (--resume it)");
}

}  // namespace

RowCounts merge_results(const std::vector<std::string>& files, const ResultsLayout& layout,
                        const StudyIdentity& study, const RunSource& source,
                        const std::string& out) {
  for (const std::string& f : files) check_manifest(f, study);
  const ResultsScan scan = scan_results(files, layout, source, TornLine::refuse);
  check_no_gaps(scan, files);
  const Selection all;
  write_manifest(manifest_path(out), study, source, all);
  return write_sorted(scan, layout, out, [](std::int64_t) { return true; });
}

}  // namespace jamsim::study
