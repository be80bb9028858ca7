#include "sim/commands.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>

#include "players/peer_channel.hpp"
#include "players/rolling_horizon.hpp"
#include "sim/input_error.hpp"
#include "sim/simulation.hpp"
#include "sim/staged_file.hpp"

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

}  // namespace

int run_command(const RunCommand& cmd, std::ostream& out, std::ostream& err) {
  Scenario scenario;
  Step steps = 0;
  try {
    scenario = load_scenario(cmd.scenario);
    if (cmd.steps && *cmd.steps < 1) {
      err << "--steps: must be at least 1 (got " << *cmd.steps << ")\n";
      return kExitBadInput;
    }
    steps = cmd.steps.value_or(scenario.steps);
    check_runnable(scenario, steps);
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return kExitBadInput;
  } catch (const UnsupportedError& e) {
    err << cmd.scenario << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  // Log messages go to the error stream handed in, so tests capture them like a terminal would.
  auto log = std::make_shared<spdlog::logger>(
      "jamsim", std::make_shared<spdlog::sinks::ostream_sink_mt>(err, /*force_flush=*/true));
  log->set_pattern("%v");
  log->set_level(cmd.verbosity < 0
                     ? spdlog::level::err
                     : (cmd.verbosity > 0 ? spdlog::level::debug : spdlog::level::info));
  for (const std::string& w : scenario.warnings) log->warn("{}: warning: {}", cmd.scenario, w);

  std::unique_ptr<FileLineWriter> trace;
  std::unique_ptr<FileLineWriter> series;
  const std::string trace_path = cmd.trace.empty() ? scenario.name + ".trace.jsonl" : cmd.trace;
  // When a first decision may pass a planner limit, the files wait under temporary names until
  // every first decision is made: one refused leaves nothing (docs/reliability.md).
  const bool stage = first_decisions_may_be_refused(scenario, steps);
  StagedFile staged_series(cmd.series, stage && !cmd.series.empty());
  StagedFile staged_trace(trace_path, stage && !cmd.no_trace);
  try {
    // The series first: if either cannot be opened, no trace file is left behind half-made.
    if (!cmd.series.empty()) series = std::make_unique<FileLineWriter>(staged_series.open_path());
    if (!cmd.no_trace) trace = std::make_unique<FileLineWriter>(staged_trace.open_path());
  } catch (const std::exception& e) {
    if (series != nullptr && cmd.series != "-") {
      series.reset();
      std::remove(staged_series.open_path().c_str());
    }
    staged_series.discard();
    staged_trace.discard();
    err << e.what() << "\n";
    return kExitBadInput;
  }

  RunOptions options;
  options.steps = steps;
  options.timings = cmd.timings;
  options.progress = cmd.verbosity >= 0;
  options.command = cmd.command_line;
  options.log = log;
  bool renamed = true;
  auto keep_files = [&] {
    renamed = staged_series.keep() && renamed;
    renamed = staged_trace.keep() && renamed;
  };
  options.on_first_decisions = keep_files;
  RunSummary summary;
  try {
    summary = run_simulation(scenario, options, trace.get(), series.get());
    keep_files();
  } catch (const PlannerLimitError& e) {
    if (staged_trace.staged() || staged_series.staged()) {
      // Refused at a first decision: as if refused before the run, nothing is left.
      trace.reset();
      series.reset();
      staged_series.discard();
      staged_trace.discard();
      err << cmd.scenario << ": " << e.key() << ": " << e.what() << " (nothing written)\n";
      return kExitBadInput;
    }
    err << cmd.scenario << ": " << e.key() << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const PeerError& e) {
    // A peer's bad or missing reply is bad input from outside jamsim, not an internal fault.
    err << cmd.scenario << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << cmd.scenario << ": internal error: " << e.what() << "\n";
    return kExitInternal;
  }
  if (!renamed) {
    err << cmd.scenario << ": cannot rename the trace or series into place\n";
    return kExitInternal;
  }
  if (cmd.verbosity < 0) return kExitOk;
  out << fmt::format("{}: {} steps\n", scenario.name, summary.steps);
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
  return kExitOk;
}

int validate_command(const std::string& path, std::ostream& out, std::ostream& err) {
  try {
    const Scenario s = load_scenario(path);
    check_runnable(s, s.steps);
    const GameSpec& g = *s.game;
    out << fmt::format("{}: ok: {} agents, {} edges, d = {}, {} steps, {} mode\n", path,
                       g.graph.agents(), g.graph.edge_count(), s.x0.cols(), s.steps,
                       g.mode == AttackMode::node ? "node" : "edge");
    for (const Role r : {Role::attacker, Role::defender})
      out << fmt::format("  {}: {}, horizon {}\n", to_string(r), to_string(s.player(r).strategy),
                         g.player(r).horizon);
    // Bounds only: validate never searches.
    for (const FirstDecisionBound& b : first_decision_bounds(s, s.steps))
      out << fmt::format(
          "  first {} decision (k={}): at most {:.4g} nodes (node_limit {}), {:.4g} bytes "
          "(memory_limit {}){}\n",
          to_string(b.role), b.k, b.nodes, s.planner.node_limit, b.bytes, s.planner.memory_limit,
          b.nodes > static_cast<double>(s.planner.node_limit) ||
                  b.bytes > static_cast<double>(s.planner.memory_limit)
              ? ": may be refused when it is made"
              : "");
    out << "  link model: " << (g.link.kind() == LinkModel::Kind::sinr ? "sinr" : "binary") << "\n";
    for (const std::string& line : g.link.describe()) out << "    " << line << "\n";
    for (const std::string& w : s.warnings) err << path << ": warning: " << w << "\n";
    return kExitOk;
  } catch (const InputError& e) {
    err << e.what() << "\n";
  } catch (const UnsupportedError& e) {
    err << path << ": " << e.what() << "\n";
  }
  return kExitBadInput;
}

}  // namespace jamsim
