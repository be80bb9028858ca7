// The jamsim command line: run, validate, trace, analyze, sweep, view.
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "app/analyze/analyze.hpp"
#include "app/cli/commands.hpp"
#include "app/scenario/overrides.hpp"
#include "app/version.hpp"
#include "app/view/view_command.hpp"

namespace {

// CLI11 clamps an integer beyond 64 bits to the nearest one it can hold and carries on; the
// scenario loader refuses such integers, and so does the command line (strtoll sees every base
// CLI11 reads as decimal, hex or octal and reports ERANGE for them).
const CLI::Validator kFitsSixtyFourBits(
    [](std::string& text) {
      errno = 0;
      char* end = nullptr;
      (void)std::strtoll(text.c_str(), &end, 0);
      if (errno == ERANGE)
        return text + " is out of range (a 64-bit integer, at most 9223372036854775807)";
      return std::string();
    },
    "INT64");

}  // namespace

int main(int argc, char** argv) {
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);

  CLI::App app{"jamsim: a discrete-event co-simulator of a jammed wireless swarm"};
  app.set_version_flag("--version", jamsim::kVersion);
  app.require_subcommand(1);

  jamsim::RunCommand run;
  run.command_line = command_line;
  std::int64_t steps = 0;
  bool quiet = false;
  bool verbose = false;
  auto* run_cmd = app.add_subcommand("run", "run a scenario and write its trace");
  run_cmd->add_option("scenario", run.scenario, "scenario YAML file")->required();
  run_cmd->add_option("--trace", run.trace,
                      "trace file (JSON Lines; default <name>.trace.jsonl, - for stdout)");
  run_cmd->add_flag("--no-trace", run.no_trace, "write no trace");
  run_cmd->add_option("--series", run.series, "CSV series file, one row per step");
  auto* steps_opt =
      run_cmd->add_option("--steps", steps, "number of steps (overrides the scenario)")
          ->check(kFitsSixtyFourBits);
  run_cmd->add_flag("--timings", run.timings,
                    "record wall time of each decision (traces then differ)");
  run_cmd->add_flag("-q,--quiet", quiet, "print nothing but errors");
  run_cmd->add_flag("-v,--verbose", verbose, "print more");
  const char* set_help = "set a scenario key: KEY=VALUE, VALUE in YAML (repeatable)";
  std::vector<std::string> run_sets;
  run_cmd->add_option("--set", run_sets, set_help)->allow_extra_args(false);

  std::string validate_path;
  std::vector<std::string> validate_sets;
  auto* validate_cmd = app.add_subcommand("validate", "check a scenario without running it");
  validate_cmd->add_option("scenario", validate_path, "scenario YAML file")->required();
  validate_cmd->add_option("--set", validate_sets, set_help)->allow_extra_args(false);

  jamsim::TraceCommand trace;
  std::int64_t from = 0;
  std::int64_t to = 0;
  std::string player;
  auto* trace_cmd = app.add_subcommand("trace", "filter or summarise a trace");
  // Not required() for CLI11: a required positional would take `diff` as the file's name.
  trace_cmd->add_option("file", trace.file, "trace file");
  trace_cmd->add_option("--type", trace.types, "event types to keep (repeatable)");
  auto* player_opt = trace_cmd->add_option("--player", player, "attacker or defender")
                         ->check(CLI::IsMember({"attacker", "defender"}));
  auto* from_opt =
      trace_cmd->add_option("--from", from, "first step to keep")->check(kFitsSixtyFourBits);
  auto* to_opt = trace_cmd->add_option("--to", to, "last step to keep")->check(kFitsSixtyFourBits);
  trace_cmd->add_flag("--summary", trace.summary, "decision counts, energy, waste and clusters");
  jamsim::TraceDiffCommand trace_diff;
  auto* diff_cmd = trace_cmd->add_subcommand(
      "diff",
      "the first record where two traces differ, and the decisions behind it (exit 0 "
      "same, 1 different, 2 bad input; docs/trace.md, \"Comparing two traces\")");
  diff_cmd->add_option("a", trace_diff.a, "first trace")->required();
  diff_cmd->add_option("b", trace_diff.b, "second trace")->required();
  diff_cmd->add_flag("--json", trace_diff.json, "print a JSON document instead of the report");
  trace_cmd->final_callback([&] {
    if (!*diff_cmd && trace.file.empty()) throw CLI::RequiredError("file");
  });

  jamsim::AnalyzeCommand analyze;
  auto* analyze_cmd =
      app.add_subcommand("analyze", "relate a scenario, and a run's trace, to the paper's theory");
  analyze_cmd->add_option("scenario", analyze.scenario, "scenario YAML file")->required();
  analyze_cmd->add_option("--trace", analyze.trace, "trace of a run of this scenario (JSON Lines)");
  analyze_cmd->add_flag("--json", analyze.json, "print a JSON document instead of the report");
  std::vector<std::string> analyze_sets;
  analyze_cmd->add_option("--set", analyze_sets, set_help)->allow_extra_args(false);

  jamsim::SweepCommand sweep;
  sweep.command_line = command_line;
  sweep.version = jamsim::kVersion;
  auto* sweep_cmd = app.add_subcommand(
      "sweep", "run a study: a scenario over grids of keys, with replications (docs/studies.md)");
  sweep_cmd->add_option("study", sweep.study, "study YAML file")->required();
  sweep_cmd->add_option("--out", sweep.out,
                        "results file (CSV; default <name>.results.csv), its manifest <out>.json");
  sweep_cmd->add_flag("--list", sweep.list, "print the runs (id, point, replication, seed)");
  sweep_cmd->add_option("-j,--jobs", sweep.jobs, "runs at once (default: the number of cores)")
      ->check(CLI::Range(1u, 4096u));
  sweep_cmd->add_flag("--resume", sweep.resume, "run only the runs the results file lacks");
  sweep_cmd->add_option("--runs", sweep.runs, "run these ids only: 3,5-9");
  sweep_cmd->add_option("--shard", sweep.shard, "run the ids = I-1 mod N only: I/N");
  sweep_cmd->add_option("--merge", sweep.merge, "merge these shards' results files")
      ->expected(1, -1);
  sweep_cmd->add_option("--traces", sweep.traces,
                        "write each run's trace as DIR/<run>.trace.jsonl");
  sweep_cmd->add_option("--scenarios", sweep.scenarios,
                        "write each run's resolved scenario as DIR/<run>.yaml");
  sweep_cmd->add_flag("--timings", sweep.timings, "a wall_seconds column (rows then differ)");
  sweep_cmd->add_flag("-q,--quiet", sweep.quiet, "no progress line and no summary");

  jamsim::ViewCommand view;
  auto* view_cmd = app.add_subcommand(
      "view", "write a trace as one self-contained HTML page to explore (docs/viewer.md)");
  view_cmd->add_option("trace", view.trace, "trace file (JSON Lines)")->required();
  view_cmd->add_option("--out", view.out, "the page (default: the trace's name with .html)");
  view_cmd->add_option("--scenario", view.scenario,
                       "the trace's scenario file, shown in the page (checked by its sha1)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : jamsim::kExitBadInput;
  }

  // Whatever a command printed must have reached standard output: a failed write is no success.
  const auto printed = [](int status) {
    if (std::cout.flush()) return status;
    std::cerr << "jamsim: standard output: cannot write\n";
    return jamsim::kExitInternal;
  };
  // A bad --set is refused (InputError: status 2) before any command reads or writes a file.
  const auto overrides = [](const std::vector<std::string>& sets) {
    std::vector<jamsim::Override> out;
    for (const std::string& s : sets) out.push_back(jamsim::parse_set_argument(s));
    return out;
  };
  try {
    if (*run_cmd) {
      run.overrides = overrides(run_sets);
      if (*steps_opt) run.steps = steps;
      run.verbosity = quiet ? -1 : (verbose ? 1 : 0);
      return printed(jamsim::run_command(run, std::cout, std::cerr));
    }
    if (*validate_cmd)
      return printed(
          jamsim::validate_command(validate_path, overrides(validate_sets), std::cout, std::cerr));
    if (*diff_cmd) return printed(jamsim::trace_diff_command(trace_diff, std::cout, std::cerr));
    if (*trace_cmd) {
      if (*player_opt) trace.player = player;
      if (*from_opt) trace.from = from;
      if (*to_opt) trace.to = to;
      return printed(jamsim::trace_command(trace, std::cout, std::cerr));
    }
    if (*view_cmd) return printed(jamsim::view_command(view, std::cout, std::cerr));
    if (*sweep_cmd) return printed(jamsim::sweep_command(sweep, std::cout, std::cerr));
    if (*analyze_cmd) {
      analyze.overrides = overrides(analyze_sets);
      return printed(jamsim::analyze_command(analyze, std::cout, std::cerr));
    }
  } catch (const jamsim::Error& e) {
    // An error a command did not report itself still gets the status its kind maps to.
    std::cerr << "jamsim: " << e.what() << "\n";
    return jamsim::exit_status(e);
  } catch (const std::exception& e) {
    std::cerr << "jamsim: internal error: " << e.what() << "\n";
    return jamsim::kExitInternal;
  } catch (...) {
    std::cerr << "jamsim: internal error: an exception that is not a std::exception\n";
    return jamsim::kExitInternal;
  }
  return jamsim::kExitBadInput;
}
