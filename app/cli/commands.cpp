#include "app/cli/commands.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>

#include "agents/connectivity.hpp"
#include "agents/generate/network_weights.hpp"
#include "app/errors/exit_status.hpp"
#include "app/errors/input_error.hpp"
#include "app/run/simulation.hpp"
#include "app/run/staged_file.hpp"
#include "players/search/rolling_horizon.hpp"

namespace jamsim {
namespace {

std::string members(const std::vector<std::vector<int>>& groups) {
  std::vector<std::string> parts;
  parts.reserve(groups.size());
  for (const auto& g : groups) parts.push_back(fmt::format("{{{}}}", fmt::join(g, ",")));
  return fmt::format("{}", fmt::join(parts, " "));
}

std::string state_text(const State& x) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    if (i > 0) out += ", ";
    if (x.cols() == 1) {
      out += fmt::format("{:.6g}", x(i, 0));
    } else {
      out += "(";
      for (Eigen::Index c = 0; c < x.cols(); ++c)
        out += fmt::format("{}{:.6g}", c ? ", " : "", x(i, c));
      out += ")";
    }
  }
  return out + "]";
}

// Whether two paths name one existing file that is not a device ("-" is standard output).
// Outputs are compared with the scenario and with each other by identity, not by name, so that a
// link, another spelling or /dev/stdout cannot slip by; a device such as /dev/null may be shared.
bool same_file(const std::string& a, const std::string& b) {
  auto identify = [](const std::string& path, struct stat& st) {
    const int rc = path == "-" ? ::fstat(STDOUT_FILENO, &st) : ::stat(path.c_str(), &st);
    return rc == 0 && !S_ISCHR(st.st_mode);
  };
  struct stat sa {};
  struct stat sb {};
  return identify(a, sa) && identify(b, sb) && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

// Why the outputs cannot be written as asked, or empty: an output that is the scenario would
// destroy it, and two outputs in one file would interleave two formats.
std::string same_file_problem(const RunCommand& cmd, const std::string& trace_path) {
  const bool trace = !cmd.no_trace;
  const bool series = !cmd.series.empty();
  if (trace && same_file(trace_path, cmd.scenario))
    return fmt::format("--trace {}: is the scenario file {}: refusing to overwrite it", trace_path,
                       cmd.scenario);
  if (series && same_file(cmd.series, cmd.scenario))
    return fmt::format("--series {}: is the scenario file {}: refusing to overwrite it", cmd.series,
                       cmd.scenario);
  if (trace && series && same_file(cmd.series, trace_path))
    return fmt::format("--series {}: is the same file as the trace {}: give them different files",
                       cmd.series, trace_path);
  return "";
}

// Closes the outputs and says what could not be written: a run whose output is lost has failed.
bool close_outputs(FileLineWriter* trace, FileLineWriter* series, std::ostream& err) {
  bool ok = true;
  for (FileLineWriter* w : {trace, series}) {
    if (w == nullptr) continue;
    const std::string problem = w->close();
    if (!problem.empty()) err << problem << "\n";
    ok = ok && problem.empty();
  }
  return ok;
}

void print_summary(const RunCommand& cmd, const std::string& name, const RunSummary& summary,
                   const std::string& trace_path, std::ostream& out) {
  out << fmt::format("{}: {} steps\n", name, summary.steps);
  out << fmt::format("clusters: {} {}\n", summary.clusters.size(), members(summary.clusters));
  out << fmt::format("state groups: {} {}\n", summary.state_groups.size(),
                     members(summary.state_groups));
  out << "final states: " << state_text(summary.x_final) << "\n";
  out << fmt::format("energy: attacker spent {:g}, defender spent {:g}, defender wasted {:g}\n",
                     summary.spent[0], summary.spent[1], summary.wasted_defender);
  out << fmt::format("decisions: attacker {}, defender {}\n", summary.decisions[0],
                     summary.decisions[1]);
  if (cmd.verbosity > 0 || !cmd.no_trace)
    if (!cmd.no_trace && trace_path != "-") out << "trace: " << trace_path << "\n";
  if (!cmd.series.empty() && cmd.series != "-") out << "series: " << cmd.series << "\n";
}

// Loads the scenario and settles the step count: an exit status when either is refused.
std::optional<int> load_for_run(const RunCommand& cmd, Scenario& scenario, Step& steps,
                                std::ostream& err) {
  try {
    scenario = load_scenario(cmd.scenario, cmd.overrides);
    if (cmd.steps && *cmd.steps < 1) {
      err << "--steps: must be at least 1 (got " << *cmd.steps << ")\n";
      return kExitBadInput;
    }
    steps = cmd.steps.value_or(scenario.steps);
    check_runnable(scenario, steps);
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return exit_status(e);
  } catch (const UnsupportedError& e) {
    err << cmd.scenario << ": " << e.what() << "\n";
    return exit_status(e);
  }
  return std::nullopt;
}

// Log messages go to the error stream handed in, so tests capture them like a terminal would.
std::shared_ptr<spdlog::logger> run_logger(const RunCommand& cmd, std::ostream& err) {
  auto log = std::make_shared<spdlog::logger>(
      "jamsim", std::make_shared<spdlog::sinks::ostream_sink_mt>(err, /*force_flush=*/true));
  log->set_pattern("%v");
  log->set_level(cmd.verbosity < 0
                     ? spdlog::level::err
                     : (cmd.verbosity > 0 ? spdlog::level::debug : spdlog::level::info));
  return log;
}

// Opens the series, then the trace (at their staged names when staged); false, with nothing left
// behind and the reason on `err`, when either cannot be opened.
bool open_outputs(const RunCommand& cmd, const std::string& trace_path, StagedFile& staged_series,
                  StagedFile& staged_trace, std::unique_ptr<FileLineWriter>& trace,
                  std::unique_ptr<FileLineWriter>& series, std::ostream& err) {
  try {
    // The series first: if either cannot be opened, no trace file is left behind half-made.
    if (!cmd.series.empty()) series = std::make_unique<FileLineWriter>(staged_series.open_path());
    // Now that the series exists, a trace path that did not exist before can be compared too.
    if (series != nullptr && !cmd.no_trace && same_file(trace_path, staged_series.open_path()))
      throw std::runtime_error(
          fmt::format("--series {}: is the same file as the trace {}: give them different files",
                      cmd.series, trace_path));
    if (!cmd.no_trace) trace = std::make_unique<FileLineWriter>(staged_trace.open_path());
  } catch (const std::exception& e) {
    if (series != nullptr && cmd.series != "-") {
      series.reset();
      std::remove(staged_series.open_path().c_str());
    }
    staged_series.discard();
    staged_trace.discard();
    err << e.what() << "\n";
    return false;
  }
  return true;
}

// What a run writes to: the writers and the staged files they write under.
struct Outputs {
  std::unique_ptr<FileLineWriter>& trace;
  std::unique_ptr<FileLineWriter>& series;
  StagedFile& staged_series;
  StagedFile& staged_trace;
};

// Not an exit status: a first decision refused, with every output discarded (the caller reports
// it as bad input, as if refused before the run).
constexpr int kExitRefusedUnwritten = -1;

// Runs the simulation into the outputs, renaming staged files into place once every first
// decision is made (`renamed` false when that failed): the run's exit status.
int simulate(const RunCommand& cmd, const Scenario& scenario, Step steps,
             const std::shared_ptr<spdlog::logger>& log, Outputs out, RunSummary& summary,
             bool& renamed, std::ostream& err) {
  RunOptions options;
  options.steps = steps;
  options.timings = cmd.timings;
  options.progress = cmd.verbosity >= 0;
  options.command = cmd.command_line;
  options.log = log;
  auto keep_files = [&] {
    renamed = out.staged_series.keep() && renamed;
    renamed = out.staged_trace.keep() && renamed;
  };
  options.on_first_decisions = keep_files;
  int status = kExitOk;
  try {
    summary = run_simulation(scenario, options, out.trace.get(), out.series.get());
    keep_files();
  } catch (const PlannerLimitError& e) {
    if (out.staged_trace.staged() || out.staged_series.staged()) {
      // Refused at a first decision: as if refused before the run, nothing is left.
      out.trace.reset();
      out.series.reset();
      out.staged_series.discard();
      out.staged_trace.discard();
      err << cmd.scenario << ": " << e.key() << ": " << e.what() << " (nothing written)\n";
      return kExitRefusedUnwritten;
    }
    err << cmd.scenario << ": " << e.key() << ": " << e.what() << "\n";
    status = exit_status(e);
  } catch (const Error& e) {
    // A peer's bad or missing reply (PeerError) is a failure from outside jamsim, not an internal
    // fault: its kind says so.
    err << cmd.scenario << ": " << e.what() << "\n";
    status = exit_status(e);
  } catch (const std::exception& e) {
    err << cmd.scenario << ": internal error: " << e.what() << "\n";
    status = kExitInternal;
  }
  return status;
}

}  // namespace

int run_command(const RunCommand& cmd, std::ostream& out, std::ostream& err) {
  Scenario scenario;
  Step steps = 0;
  if (const std::optional<int> refused = load_for_run(cmd, scenario, steps, err)) return *refused;
  const std::shared_ptr<spdlog::logger> log = run_logger(cmd, err);
  for (const std::string& w : scenario.warnings) log->warn("{}: warning: {}", cmd.scenario, w);

  std::unique_ptr<FileLineWriter> trace;
  std::unique_ptr<FileLineWriter> series;
  const std::string trace_path = cmd.trace.empty() ? scenario.name + ".trace.jsonl" : cmd.trace;
  if (const std::string problem = same_file_problem(cmd, trace_path); !problem.empty()) {
    err << problem << "\n";
    return kExitBadInput;
  }
  // When a first decision may pass a planner limit, the files wait under temporary names until
  // every first decision is made: one refused leaves nothing (docs/reliability.md).
  const bool stage = first_decisions_may_be_refused(scenario, steps);
  StagedFile staged_series(cmd.series, stage && !cmd.series.empty());
  StagedFile staged_trace(trace_path, stage && !cmd.no_trace);
  if (!open_outputs(cmd, trace_path, staged_series, staged_trace, trace, series, err))
    return kExitBadInput;

  RunSummary summary;
  bool renamed = true;
  const int status =
      simulate(cmd, scenario, steps, log, Outputs{trace, series, staged_series, staged_trace},
               summary, renamed, err);
  if (status == kExitRefusedUnwritten) return exit_status(ErrorKind::bad_input);
  // A run whose trace or series could not be written has failed, whatever else it did.
  if (!close_outputs(trace.get(), series.get(), err)) return kExitInternal;
  if (!renamed) {
    err << cmd.scenario << ": cannot rename the trace or series into place\n";
    return kExitInternal;
  }
  if (status != kExitOk || cmd.verbosity < 0) return status;
  print_summary(cmd, scenario.name, summary, trace_path, out);
  if (!out.flush()) {
    err << "standard output: cannot write\n";
    return kExitInternal;
  }
  return kExitOk;
}

namespace {

// A generated network's facts (docs/scenario.md, "Generated networks"): edge connectivity is a
// max-flow per agent, so it is given only while n * m stays below kCheapConnectivity.
void print_generated(const Scenario& s, std::ostream& out) {
  constexpr double kCheapConnectivity = 1e7;
  const Graph& graph = s.game->graph;
  const GeneratedNetworkInfo& info = *s.generated;
  const std::vector<int> d = degrees(graph.agents(), graph.edges());
  const auto [lo, hi] = std::minmax_element(d.begin(), d.end());
  out << fmt::format("  generated: {}, n = {}, m = {}, degrees {}..{}", info.kind, graph.agents(),
                     graph.edge_count(), *lo, *hi);
  if (static_cast<double>(graph.agents()) * graph.edge_count() <= kCheapConnectivity)
    out << fmt::format(", edge connectivity {}", edge_connectivity(graph));
  out << "\n";
  if (info.connect.empty()) return;  // a kind that draws nothing
  out << fmt::format("  seed {} after {} {} (connect {}", info.seed, info.tries,
                     info.tries == 1 ? "try" : "tries", info.connect);
  if (graph.agents() < info.drawn_agents)
    out << fmt::format(": kept {} of {} agents", graph.agents(), info.drawn_agents);
  out << ")\n";
}

}  // namespace

int validate_command(const std::string& path, std::ostream& out, std::ostream& err) {
  return validate_command(path, {}, out, err);
}

int validate_command(const std::string& path, const std::vector<Override>& overrides,
                     std::ostream& out, std::ostream& err) {
  try {
    const Scenario s = load_scenario(path, overrides);
    check_runnable(s, s.steps);
    const GameSpec& g = *s.game;
    out << fmt::format("{}: ok: {} agents, {} edges, d = {}, {} steps, {} mode\n", path,
                       g.graph.agents(), g.graph.edge_count(), s.x0.cols(), s.steps,
                       g.mode == AttackMode::node ? "node" : "edge");
    if (s.generated) print_generated(s, out);
    for (const Role r : {Role::attacker, Role::defender})
      out << fmt::format("  {}: {}, horizon {}\n", to_string(r), to_string(s.player(r).strategy),
                         g.player(r).horizon);
    // Bounds only: validate never searches.
    for (const FirstDecisionBound& b : first_decision_bounds(s, s.steps))
      out << fmt::format(
          "  first {} decision (k={}): at most {:.4g} nodes (node_limit {}), {:.4g} bytes "
          "(memory_limit {}){}\n",
          to_string(b.role), b.k, b.nodes, s.player(b.role).planner.node_limit, b.bytes,
          s.player(b.role).planner.memory_limit,
          b.nodes > static_cast<double>(s.player(b.role).planner.node_limit) ||
                  b.bytes > static_cast<double>(s.player(b.role).planner.memory_limit)
              ? ": may be refused when it is made"
              : "");
    out << "  link model: " << to_string(g.link.kind()) << "\n";
    for (const std::string& line : g.link.describe()) out << "    " << line << "\n";
    for (const std::string& w : s.warnings) err << path << ": warning: " << w << "\n";
    return kExitOk;
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return exit_status(e);
  } catch (const UnsupportedError& e) {
    err << path << ": " << e.what() << "\n";
    return exit_status(e);
  }
}

}  // namespace jamsim
