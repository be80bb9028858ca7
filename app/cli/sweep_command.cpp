// `jamsim sweep STUDY`: a study's runs into one results file (docs/studies.md). The study file is
// read and checked against its scenario before anything is written (exit 2); the runs then go to
// the executor, each a row whatever becomes of it (invalid and failed runs do not stop a study).
#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <sstream>

#include "app/cli/commands.hpp"
#include "app/errors/input_error.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/yaml_reader.hpp"
#include "app/study/check_study.hpp"
#include "app/study/exit_rule.hpp"
#include "app/study/list_lengths.hpp"
#include "app/study/merge.hpp"
#include "app/study/mpi_executor.hpp"
#include "app/study/mpi_session.hpp"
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

// The base scenario's bytes (bounded like any YAML file), an error of the study's `scenario` key
// when they cannot be read.
std::string read_scenario(const study::Study& s) {
  std::string text;
  try {
    text = yaml::read_document_file(s.scenario);
  } catch (const InputError& e) {
    throw InputError(s.path, s.scenario_where.line, s.scenario_where.column, "scenario",
                     s.scenario + ": " + e.message());
  }
  if (text.size() > yaml::kMaxDocumentBytes)
    throw InputError(s.path, s.scenario_where.line, s.scenario_where.column, "scenario",
                     s.scenario + ": larger than the " + std::to_string(yaml::kMaxDocumentBytes) +
                         " bytes a scenario may have");
  return text;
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

// Everything a sweep needs before it runs, read and checked on every rank alike.
struct Prepared {
  std::string study_text, scenario_text;
  std::optional<study::Study> study;
  std::optional<RunPlan> plan;
  study::StudyRun run;
  study::StudyIdentity id;
  study::RunSource source;
};

void prepare(const SweepCommand& cmd, Prepared& p) {
  p.study_text = yaml::read_document_file(cmd.study);
  const study::Study& s = p.study.emplace(study::parse_study(p.study_text, cmd.study));
  p.scenario_text = read_scenario(s);
  const study::ListLengths lengths = study::list_lengths(s, p.scenario_text);
  study::check_study(
      s,
      [&](const std::vector<Override>& o) { (void)parse_scenario(p.scenario_text, s.scenario, o); },
      lengths);
  const RunPlan& plan = p.plan.emplace(s, lengths);
  p.run = {&plan,      s.scenario,    p.scenario_text, layout_of(s, cmd.timings),
           cmd.traces, cmd.scenarios, cmd.command_line};
  p.id = identity_of(s, p.study_text, p.scenario_text, cmd.version);
  p.source = {plan.run_count(), [&plan](std::int64_t i) { return plan.run(i); }};
}

// The runs, on this machine's threads or over the MPI world (rank 0 writing the one file).
int run_runs(const SweepCommand& cmd, const Prepared& p, const study::MpiSession& mpi,
             std::ostream& out, std::ostream& err) {
  const study::Study& s = *p.study;
  const study::StopSignals stop;
  std::unique_ptr<study::ProgressLine> progress;
  study::StudyRunOptions options;
  options.out = out_path(cmd, s);
  options.resume = cmd.resume;
  options.selection = selection_of(cmd, p.source.count);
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
  study::MpiExecuteOptions on_ranks;
  on_ranks.on_stop = [&err, &s] {
    err << s.path << ": stopped by a signal; the rows written stay, `--resume` completes it\n";
  };
  const std::optional<study::StudyOutcome> outcome = study::run_study_mpi(
      mpi, options, p.run.layout, p.id, p.source,
      [&p](const study::RunPoint& point) { return study::run_point(p.run, point); }, on_ranks);
  if (!outcome) return kExitOk;  // a rank other than 0: rank 0 reports for the study
  if (progress) progress->finish();
  if (outcome->interrupted)
    err << fmt::format("{}: stopped by a signal after {} runs; `--resume` completes it\n", s.path,
                       outcome->ran);
  if (!cmd.quiet) print_counts(out, s.name, outcome->counts, options.out);
  return study::study_exit_status(outcome->counts.failed, stop.signal());
}

// --list and --merge, which run nothing.
int list_or_merge(const SweepCommand& cmd, const Prepared& p, std::ostream& out) {
  if (cmd.list) {
    study::write_run_list(out, *p.plan);
    return kExitOk;
  }
  const std::string path = out_path(cmd, *p.study);
  const study::RowCounts counts =
      study::merge_results(cmd.merge, p.run.layout, p.id, p.source, path);
  if (!cmd.quiet) print_counts(out, p.study->name, counts, path);
  return counts.failed > 0 ? kExitRunFailed : kExitOk;
}

}  // namespace

int sweep_command(const SweepCommand& cmd, std::ostream& out, std::ostream& err) {
  std::optional<study::MpiSession> mpi;
  try {
    mpi.emplace();
  } catch (const study::MpiLaunchError& e) {
    err << "jamsim sweep: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "jamsim sweep: " << e.what() << "\n";
    return kExitInternal;
  }
  // Every rank reads and checks the study; only rank 0 speaks, for all of them.
  std::ostringstream silent;
  std::ostream& say = mpi->root() ? err : silent;
  Prepared p;
  int status = kExitOk;
  try {
    if (mpi->parallel() && (cmd.list || !cmd.merge.empty()))
      throw InputError(cmd.list ? "--list" : "--merge", 0, 0, "",
                       "runs nothing: give it without mpirun");
    prepare(cmd, p);
    if (cmd.list || !cmd.merge.empty()) return list_or_merge(cmd, p, out);
    if (!cmd.traces.empty()) make_dir("--traces", cmd.traces);
    if (!cmd.scenarios.empty()) make_dir("--scenarios", cmd.scenarios);
  } catch (const InputError& e) {
    say << e.what() << "\n";
    status = kExitBadInput;
  } catch (const std::exception& e) {
    say << cmd.study << ": " << e.what() << "\n";
    status = kExitInternal;
  }
  if (!mpi->all_ready(status == kExitOk)) return status == kExitOk ? kExitBadInput : status;
  try {
    return run_runs(cmd, p, *mpi, mpi->root() ? out : silent, say);
  } catch (const InputError& e) {
    say << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    say << cmd.study << ": " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace jamsim
