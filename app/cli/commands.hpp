// The jamsim subcommands, as functions the command line (app/cli/main.cpp) and tests call. Each
// returns the process exit status: 0 ok, 2 bad input (nothing written), 3 a run that started and
// failed (its trace is kept), 1 internal error or an output that could not be written.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "app/errors/exit_status.hpp"
#include "app/scenario/override.hpp"
#include "sim/step.hpp"

namespace jamsim {

struct RunCommand {
  std::string scenario;
  std::string trace;  // empty: <scenario name>.trace.jsonl; "-": standard output
  bool no_trace = false;
  std::string series;  // empty: none
  std::optional<Step> steps;
  bool timings = false;
  int verbosity = 0;  // -1 quiet, 0 normal, 1 verbose
  std::string command_line;
  std::vector<Override> overrides;  // --set, in order
};
int run_command(const RunCommand& cmd, std::ostream& out, std::ostream& err);

int validate_command(const std::string& scenario, std::ostream& out, std::ostream& err);
int validate_command(const std::string& scenario, const std::vector<Override>& overrides,
                     std::ostream& out, std::ostream& err);

struct TraceCommand {
  std::string file;
  std::vector<std::string> types;
  std::optional<std::string> player;
  std::optional<Step> from;
  std::optional<Step> to;
  bool summary = false;
};
int trace_command(const TraceCommand& cmd, std::ostream& out, std::ostream& err);

// `jamsim trace diff A B` (docs/trace.md, "Comparing two traces"): 0 when the traces agree, 1 when
// they differ (like diff), 2 when either is not a readable trace.
struct TraceDiffCommand {
  std::string a;
  std::string b;
  bool json = false;
};
int trace_diff_command(const TraceDiffCommand& cmd, std::ostream& out, std::ostream& err);

// `jamsim sweep STUDY` (docs/studies.md): 0 when every run is ok or invalid, 3 when some failed,
// 2 for a bad study file (nothing run), 1 when a file cannot be written, 128 + a signal's number
// when SIGINT or SIGTERM stopped it (`--resume` completes it).
struct SweepCommand {
  std::string study;
  std::string out;  // empty: <name>.results.csv (<name>.shard-I-N.results.csv for a shard)
  bool list = false;
  unsigned jobs = 0;  // 0: the number of cores
  bool resume = false;
  std::string runs;                // --runs 3,5-9
  std::string shard;               // --shard I/N
  std::vector<std::string> merge;  // --merge FILE...
  std::string traces;              // --traces DIR
  std::string scenarios;           // --scenarios DIR
  bool timings = false;
  bool quiet = false;
  std::string command_line;
  std::string version;
};
int sweep_command(const SweepCommand& cmd, std::ostream& out, std::ostream& err);

}  // namespace jamsim
