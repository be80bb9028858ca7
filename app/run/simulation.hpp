// One run of a scenario: builds the processes (swarm, link layer, attacker, defender, recorder,
// progress), wires them to a kernel and runs it. Two Simulations share nothing.
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "app/scenario/scenario.hpp"
#include "app/trace/line_writer.hpp"
#include "app/trace/recorder.hpp"
#include "players/error.hpp"

namespace jamsim {

// A part of a scenario that jamsim does not run yet, or cannot run as configured; the command
// line reports it like bad input (exit status 2).
class UnsupportedError : public Error {
 public:
  explicit UnsupportedError(const std::string& what) : Error(what, ErrorKind::bad_input) {}
};

struct RunOptions {
  std::optional<Step> steps;  // overrides the scenario's
  bool timings = false;       // wall time in decision events (traces then differ run to run)
  bool progress = false;      // a progress line on stderr for long runs
  std::string command;        // recorded in the trace header
  std::shared_ptr<spdlog::logger> log;  // optional: decisions at debug level, progress at info
  // Called once every player that may plan has made its first decision within the run (never
  // when none plans).
  std::function<void()> on_first_decisions;
};

// Throws UnsupportedError before anything runs when a strategy is not built yet, or when a
// rolling-horizon player's first decision is known not to fit in planner.node_limit or
// planner.memory_limit (its attacker move list alone passes one). Never searches.
void check_runnable(const Scenario& scenario, Step steps);

// What the first decision of a planning player may need, by cheap and honest upper bounds.
struct FirstDecisionBound {
  Role role = Role::attacker;
  Step k = 0;
  double nodes = 0.0;       // created nodes (tree_size_bound)
  double moves = 0.0;       // the attacker move list's length (exact)
  double move_bytes = 0.0;  // what that list holds
  double bytes = 0.0;       // the list and every created node's share of the scratch
  bool certain = false;     // moves and move_bytes are those of the real decision, not a bound
};
std::vector<FirstDecisionBound> first_decision_bounds(const Scenario& scenario, Step steps);
// Whether a first decision may pass a planner limit (so the run's files wait until they are made).
bool first_decisions_may_be_refused(const Scenario& scenario, Step steps);

// Runs the scenario to the end (or to the first error, which is rethrown after the recorder has
// closed the trace with an error event and the summary so far).
RunSummary run_simulation(const Scenario& scenario, const RunOptions& options, LineWriter* trace,
                          LineWriter* series);

}  // namespace jamsim
