// One run of a scenario: builds the processes (swarm, link layer, attacker, defender, recorder,
// progress), wires them to a kernel and runs it. Two Simulations share nothing.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

#include <spdlog/spdlog.h>

#include "app/scenario/scenario.hpp"
#include "app/trace/line_writer.hpp"
#include "app/trace/recorder.hpp"

namespace jamsim {

// A part of a scenario that jamsim does not run yet, or cannot run as configured; the command
// line reports it like bad input (exit status 2).
class UnsupportedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunOptions {
  std::optional<Step> steps;  // overrides the scenario's
  bool timings = false;       // wall time in decision events (traces then differ run to run)
  bool progress = false;      // a progress line on stderr for long runs
  std::string command;        // recorded in the trace header
  std::shared_ptr<spdlog::logger> log;  // optional: decisions at debug level, progress at info
};

// Throws UnsupportedError before anything runs when a strategy is not built yet, or when a
// rolling-horizon player's first decision cannot fit in planner.node_limit.
void check_runnable(const Scenario& scenario, Step steps);

// Runs the scenario to the end (or to the first error, which is rethrown after the recorder has
// closed the trace with an error event and the summary so far).
RunSummary run_simulation(const Scenario& scenario, const RunOptions& options, LineWriter* trace,
                          LineWriter* series);

}  // namespace jamsim
