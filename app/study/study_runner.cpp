#include "app/study/study_runner.hpp"

#include <filesystem>
#include <optional>

namespace jamsim::study {

namespace {

// The results file to append to, and which runs it already holds.
struct Opened {
  std::optional<ResultsWriter> writer;
  std::vector<bool> done;  // by run id
};

Opened open_results(const StudyRunOptions& options, const ResultsLayout& layout,
                    const StudyIdentity& study, const RunSource& source) {
  Opened o;
  o.done.assign(static_cast<std::size_t>(source.count), false);
  std::error_code ec;
  if (options.resume && std::filesystem::exists(options.out, ec)) {
    check_manifest(options.out, study);
    const ResultsScan scan = scan_results({options.out}, layout, source, TornLine::drop);
    for (const std::string& n : scan.notes)
      if (options.note) options.note(n);
    for (std::int64_t id = 0; id < source.count; ++id)
      o.done[static_cast<std::size_t>(id)] = scan.has(id);
    write_manifest(manifest_path(options.out), study, source, options.selection);
    const auto& file = scan.files.front();
    o.writer.emplace(file.header ? ResultsWriter::append(options.out, file.complete_bytes)
                                 : ResultsWriter::create(options.out, layout));
    return o;
  }
  // The manifest goes first, so that a results file never exists without one.
  write_manifest(manifest_path(options.out), study, source, options.selection);
  o.writer.emplace(ResultsWriter::create(options.out, layout));
  return o;
}

}  // namespace

StudyOutcome run_study(const StudyRunOptions& options, const ResultsLayout& layout,
                       const StudyIdentity& study, const RunSource& source,
                       const RunFunction& run) {
  Opened opened = open_results(options, layout, study, source);
  const Selection& selection = options.selection;
  std::int64_t selected = 0, already = 0;
  for (auto id = selection.next(0, source.count); id; id = selection.next(*id + 1, source.count)) {
    ++selected;
    if (opened.done[static_cast<std::size_t>(*id)]) ++already;
  }
  if (options.started) options.started(selected, already);
  std::int64_t cursor = 0;
  const NextId next = [&]() -> std::optional<std::int64_t> {
    auto id = selection.next(cursor, source.count);
    while (id && opened.done[static_cast<std::size_t>(*id)])
      id = selection.next(*id + 1, source.count);
    if (id) cursor = *id + 1;
    return id;
  };
  const Executor& executor = options.executor ? options.executor : Executor(execute);
  const ExecuteCounts ran = executor(next, source, run, layout, *opened.writer, options.execute);
  opened.writer->close();
  StudyOutcome outcome;
  outcome.ran = ran.done();
  outcome.interrupted = ran.interrupted;
  if (ran.interrupted) {
    outcome.counts = RowCounts{ran.ok, ran.invalid, ran.failed};
    return outcome;
  }
  const ResultsScan final_scan = scan_results({options.out}, layout, source, TornLine::refuse);
  outcome.counts = write_sorted(final_scan, layout, options.out,
                                [&](std::int64_t id) { return selection.contains(id); });
  return outcome;
}

}  // namespace jamsim::study
