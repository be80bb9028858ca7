// `jamsim sweep STUDY`: a study's runs into one results file (docs/studies.md). The study file is
// read and checked against its scenario before anything is written (exit 2); the runs then go to
// the executor, each a row whatever becomes of it (invalid and failed runs do not stop a study).
#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/cli/commands.hpp"
#include "app/errors/input_error.hpp"
#include "app/scenario/scenario.hpp"
#include "app/study/check_study.hpp"
#include "app/study/exit_rule.hpp"
#include "app/study/list_lengths.hpp"
#include "app/study/merge.hpp"
#include "app/study/progress_line.hpp"
#include "app/study/run_list.hpp"
#include "app/study/stop_signals.hpp"
#include "app/study/study_file.hpp"
#include "app/study/study_run.hpp"
#include "app/study/study_runner.hpp"
#include "app/trace/recorder.hpp"

namespace jamsim {
namespace {

using study::RunPlan;

std::string read_scenario(const study::Study& s) {
  std::ifstream in(s.scenario, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in || in.bad())
    throw InputError(s.path, s.scenario_where.line, s.scenario_where.column, "scenario",
                     "cannot read the scenario file " + s.scenario);
  return text.str();
}

study::StudyIdentity identity_of(const study::Study& s, const std::string& study_text,
                                 const std::string& scenario_text, const std::string& version) {
  study::StudyIdentity id;
  id.name = s.name;
  id.study_sha1 = sha1_hex(study_text);
  id.scenario_sha1 = sha1_hex(scenario_text);
  for (const study::Setting& setting : s.set)
    id.set.push_back({setting.key, setting.value.canonical});
  id.version = version;
  id.seed = s.seed;
  id.replications = s.replications;
  for (const auto* axes : {&s.grid, &s.zip})
    for (const study::Axis& axis : *axes) {
      study::ManifestAxis m{axis.key, {}};
      for (std::int64_t i = 0; i < axis.size(); ++i) m.values.push_back(axis.value(i).canonical);
      id.axes.push_back(std::move(m));
    }
  for (const study::RandomKey& r : s.random) id.random.push_back(r.key);
  return id;
}

study::ResultsLayout layout_of(const study::Study& s, bool timings) {
  study::ResultsLayout layout;
  for (const auto* axes : {&s.grid, &s.zip})
    for (const study::Axis& axis : *axes) layout.axes.push_back(axis.key);
  for (const study::RandomKey& r : s.random) layout.random.push_back(r.key);
  layout.metrics = s.metrics;
  layout.timings = timings;
  return layout;
}

study::Selection selection_of(const SweepCommand& cmd, std::int64_t count) {
  study::Selection selection;
  if (!cmd.runs.empty()) selection = study::Selection::runs(cmd.runs, count);
  if (!cmd.shard.empty()) selection = selection & study::Selection::shard(cmd.shard);
  return selection;
}

// The default results file: the study's name, and the shard's, so shards never share a file.
std::string out_path(const SweepCommand& cmd, const study::Study& s) {
  if (!cmd.out.empty()) return cmd.out;
  if (cmd.shard.empty()) return s.name + ".results.csv";
  std::string shard = cmd.shard;
  std::replace(shard.begin(), shard.end(), '/', '-');
  return s.name + ".shard-" + shard + ".results.csv";
}

void make_dir(const std::string& option, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw InputError(option, 0, 0, "", dir + ": cannot create the directory");
}

void print_counts(std::ostream& out, const std::string& what, const study::RowCounts& c,
                  const std::string& path) {
  out << fmt::format("{}: {} runs: {} ok, {} invalid, {} failed\nresults: {}\n", what, c.rows(),
                     c.ok, c.invalid, c.failed, path);
}

int run_runs(const SweepCommand& cmd, const study::Study& s, const RunPlan& plan,
             const study::StudyRun& run, const study::StudyIdentity& id, std::ostream& out,
             std::ostream& err) {
  const study::RunSource source{plan.run_count(), [&plan](std::int64_t i) { return plan.run(i); }};
  study::StopSignals stop;
  std::unique_ptr<study::ProgressLine> progress;
  study::StudyRunOptions options;
  options.out = out_path(cmd, s);
  options.resume = cmd.resume;
  options.selection = selection_of(cmd, plan.run_count());
  options.execute.jobs = cmd.jobs;
  options.execute.stop_requested = [&stop] { return stop.requested(); };
  options.execute.on_row = [&progress](const study::ExecuteCounts& c) {
    if (progress) progress->update(c.done(), c.failed);
  };
  options.note = [&err](const std::string& note) { err << note << "\n"; };
  options.started = [&](std::int64_t selected, std::int64_t already) {
    progress = std::make_unique<study::ProgressLine>(
        STDOUT_FILENO, study::ProgressLine::wanted(STDOUT_FILENO, cmd.quiet), selected, already);
  };
  const study::StudyOutcome outcome =
      study::run_study(options, run.layout, id, source,
                       [&run](const study::RunPoint& p) { return study::run_point(run, p); });
  if (progress) progress->finish();
  if (outcome.interrupted)
    err << fmt::format("{}: stopped by a signal after {} runs; `--resume` completes it\n", s.path,
                       outcome.ran);
  if (!cmd.quiet) print_counts(out, s.name, outcome.counts, options.out);
  return study::study_exit_status(outcome.counts.failed, stop.signal());
}

}  // namespace

int sweep_command(const SweepCommand& cmd, std::ostream& out, std::ostream& err) {
  try {
    std::ifstream in(cmd.study, std::ios::binary);
    std::ostringstream study_text;
    study_text << in.rdbuf();
    if (!in) throw InputError(cmd.study, 0, 0, "", "cannot read the study file");
    const study::Study s = study::parse_study(study_text.str(), cmd.study);
    const std::string scenario_text = read_scenario(s);
    const study::ListLengths lengths = study::list_lengths(s, scenario_text);
    study::check_study(
        s,
        [&](const std::vector<Override>& o) { (void)parse_scenario(scenario_text, s.scenario, o); },
        lengths);
    const RunPlan plan(s, lengths);
    if (cmd.list) {
      study::write_run_list(out, plan);
      return kExitOk;
    }
    study::StudyRun run{&plan,      s.scenario,    scenario_text,   layout_of(s, cmd.timings),
                        cmd.traces, cmd.scenarios, cmd.command_line};
    const study::StudyIdentity id = identity_of(s, study_text.str(), scenario_text, cmd.version);
    if (!cmd.merge.empty()) {
      const study::RunSource source{plan.run_count(),
                                    [&plan](std::int64_t i) { return plan.run(i); }};
      const std::string path = out_path(cmd, s);
      const study::RowCounts counts = study::merge_results(cmd.merge, run.layout, id, source, path);
      if (!cmd.quiet) print_counts(out, s.name, counts, path);
      return counts.failed > 0 ? kExitRunFailed : kExitOk;
    }
    if (!cmd.traces.empty()) make_dir("--traces", cmd.traces);
    if (!cmd.scenarios.empty()) make_dir("--scenarios", cmd.scenarios);
    return run_runs(cmd, s, plan, run, id, out, err);
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << cmd.study << ": " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace jamsim
