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

constexpr const char* kSetHelp = "set a scenario key: KEY=VALUE, VALUE in YAML (repeatable)";

// Each command's options as CLI11 fills them, and the subcommand that says it was chosen.
struct RunCli {
  jamsim::RunCommand cmd;
  std::int64_t steps = 0;
  bool quiet = false;
  bool verbose = false;
  std::vector<std::string> sets;
  CLI::App* sub = nullptr;
  CLI::Option* steps_opt = nullptr;
};

struct ValidateCli {
  std::string path;
  std::vector<std::string> sets;
  CLI::App* sub = nullptr;
};

struct TraceCli {
  jamsim::TraceCommand cmd;
  jamsim::TraceDiffCommand diff;
  std::int64_t from = 0;
  std::int64_t to = 0;
  std::string player;
  CLI::App* sub = nullptr;
  CLI::App* diff_sub = nullptr;
  CLI::Option* player_opt = nullptr;
  CLI::Option* from_opt = nullptr;
  CLI::Option* to_opt = nullptr;
};

struct AnalyzeCli {
  jamsim::AnalyzeCommand cmd;
  std::vector<std::string> sets;
  CLI::App* sub = nullptr;
};

struct SweepCli {
  jamsim::SweepCommand cmd;
  CLI::App* sub = nullptr;
};

struct ViewCli {
  jamsim::ViewCommand cmd;
  CLI::App* sub = nullptr;
};

void add_run(CLI::App& app, RunCli& c) {
  auto* sub = app.add_subcommand("run", "run a scenario and write its trace");
  sub->add_option("scenario", c.cmd.scenario, "scenario YAML file")->required();
  sub->add_option("--trace", c.cmd.trace,
                  "trace file (JSON Lines; default <name>.trace.jsonl, - for stdout)");
  sub->add_flag("--no-trace", c.cmd.no_trace, "write no trace");
  sub->add_option("--series", c.cmd.series, "CSV series file, one row per step");
  c.steps_opt = sub->add_option("--steps", c.steps, "number of steps (overrides the scenario)")
                    ->check(kFitsSixtyFourBits);
  sub->add_flag("--timings", c.cmd.timings,
                "record wall time of each decision (traces then differ)");
  sub->add_flag("-q,--quiet", c.quiet, "print nothing but errors");
  sub->add_flag("-v,--verbose", c.verbose, "print more");
  sub->add_option("--set", c.sets, kSetHelp)->allow_extra_args(false);
  c.sub = sub;
}

void add_validate(CLI::App& app, ValidateCli& c) {
  c.sub = app.add_subcommand("validate", "check a scenario without running it");
  c.sub->add_option("scenario", c.path, "scenario YAML file")->required();
  c.sub->add_option("--set", c.sets, kSetHelp)->allow_extra_args(false);
}

void add_trace(CLI::App& app, TraceCli& c) {
  auto* sub = app.add_subcommand("trace", "filter or summarise a trace");
  // Not required() for CLI11: a required positional would take `diff` as the file's name.
  sub->add_option("file", c.cmd.file, "trace file");
  sub->add_option("--type", c.cmd.types, "event types to keep (repeatable)");
  c.player_opt = sub->add_option("--player", c.player, "attacker or defender")
                     ->check(CLI::IsMember({"attacker", "defender"}));
  c.from_opt = sub->add_option("--from", c.from, "first step to keep")->check(kFitsSixtyFourBits);
  c.to_opt = sub->add_option("--to", c.to, "last step to keep")->check(kFitsSixtyFourBits);
  sub->add_flag("--summary", c.cmd.summary, "decision counts, energy, waste and clusters");
  auto* diff = sub->add_subcommand(
      "diff",
      "the first record where two traces differ, and the decisions behind it (exit 0 "
      "same, 1 different, 2 bad input; docs/trace.md, \"Comparing two traces\")");
  diff->add_option("a", c.diff.a, "first trace")->required();
  diff->add_option("b", c.diff.b, "second trace")->required();
  diff->add_flag("--json", c.diff.json, "print a JSON document instead of the report");
  sub->final_callback([&c, diff] {
    if (!*diff && c.cmd.file.empty()) throw CLI::RequiredError("file");
  });
  c.sub = sub;
  c.diff_sub = diff;
}

void add_analyze(CLI::App& app, AnalyzeCli& c) {
  c.sub =
      app.add_subcommand("analyze", "relate a scenario, and a run's trace, to the paper's theory");
  c.sub->add_option("scenario", c.cmd.scenario, "scenario YAML file")->required();
  c.sub->add_option("--trace", c.cmd.trace, "trace of a run of this scenario (JSON Lines)");
  c.sub->add_flag("--json", c.cmd.json, "print a JSON document instead of the report");
  c.sub->add_option("--set", c.sets, kSetHelp)->allow_extra_args(false);
}

void add_sweep(CLI::App& app, SweepCli& c) {
  auto* sub = app.add_subcommand(
      "sweep", "run a study: a scenario over grids of keys, with replications (docs/studies.md)");
  jamsim::SweepCommand& s = c.cmd;
  sub->add_option("study", s.study, "study YAML file")->required();
  sub->add_option("--out", s.out,
                  "results file (CSV; default <name>.results.csv), its manifest <out>.json");
  sub->add_flag("--list", s.list, "print the runs (id, point, replication, seed)");
  sub->add_option("-j,--jobs", s.jobs, "runs at once (default: the number of cores)")
      ->check(CLI::Range(1u, 4096u));
  sub->add_flag("--resume", s.resume, "run only the runs the results file lacks");
  sub->add_option("--runs", s.runs, "run these ids only: 3,5-9");
  sub->add_option("--shard", s.shard, "run the ids = I-1 mod N only: I/N");
  sub->add_option("--merge", s.merge, "merge these shards' results files")->expected(1, -1);
  sub->add_option("--traces", s.traces, "write each run's trace as DIR/<run>.trace.jsonl");
  sub->add_option("--scenarios", s.scenarios,
                  "write each run's resolved scenario as DIR/<run>.yaml");
  sub->add_flag("--timings", s.timings, "a wall_seconds column (rows then differ)");
  sub->add_flag("-q,--quiet", s.quiet, "no progress line and no summary");
  c.sub = sub;
}

void add_view(CLI::App& app, ViewCli& c) {
  c.sub = app.add_subcommand(
      "view", "write a trace as one self-contained HTML page to explore (docs/viewer.md)");
  c.sub->add_option("trace", c.cmd.trace, "trace file (JSON Lines)")->required();
  c.sub->add_option("--out", c.cmd.out, "the page (default: the trace's name with .html)");
  c.sub->add_option("--scenario", c.cmd.scenario,
                    "the trace's scenario file, shown in the page (checked by its sha1)");
}

// A bad --set is refused (InputError: status 2) before any command reads or writes a file.
std::vector<jamsim::Override> overrides(const std::vector<std::string>& sets) {
  std::vector<jamsim::Override> out;
  for (const std::string& s : sets) out.push_back(jamsim::parse_set_argument(s));
  return out;
}

// Whatever a command printed must have reached standard output: a failed write is no success.
int printed(int status) {
  if (std::cout.flush()) return status;
  std::cerr << "jamsim: standard output: cannot write\n";
  return jamsim::kExitInternal;
}

}  // namespace

int main(int argc, char** argv) {
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);

  CLI::App app{"jamsim: a discrete-event co-simulator of a jammed wireless swarm"};
  app.set_version_flag("--version", jamsim::kVersion);
  app.require_subcommand(1);
  RunCli run;
  run.cmd.command_line = command_line;
  ValidateCli validate;
  TraceCli trace;
  AnalyzeCli analyze;
  SweepCli sweep;
  sweep.cmd.command_line = command_line;
  sweep.cmd.version = jamsim::kVersion;
  ViewCli view;
  add_run(app, run);
  add_validate(app, validate);
  add_trace(app, trace);
  add_analyze(app, analyze);
  add_sweep(app, sweep);
  add_view(app, view);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : jamsim::kExitBadInput;
  }

  try {
    if (*run.sub) {
      run.cmd.overrides = overrides(run.sets);
      if (*run.steps_opt) run.cmd.steps = run.steps;
      run.cmd.verbosity = run.quiet ? -1 : (run.verbose ? 1 : 0);
      return printed(jamsim::run_command(run.cmd, std::cout, std::cerr));
    }
    if (*validate.sub)
      return printed(
          jamsim::validate_command(validate.path, overrides(validate.sets), std::cout, std::cerr));
    if (*trace.diff_sub)
      return printed(jamsim::trace_diff_command(trace.diff, std::cout, std::cerr));
    if (*trace.sub) {
      if (*trace.player_opt) trace.cmd.player = trace.player;
      if (*trace.from_opt) trace.cmd.from = trace.from;
      if (*trace.to_opt) trace.cmd.to = trace.to;
      return printed(jamsim::trace_command(trace.cmd, std::cout, std::cerr));
    }
    if (*view.sub) return printed(jamsim::view_command(view.cmd, std::cout, std::cerr));
    if (*sweep.sub) return printed(jamsim::sweep_command(sweep.cmd, std::cout, std::cerr));
    if (*analyze.sub) {
      analyze.cmd.overrides = overrides(analyze.sets);
      return printed(jamsim::analyze_command(analyze.cmd, std::cout, std::cerr));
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
