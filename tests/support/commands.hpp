// The subcommands run in-process with their output captured: the one helper of the command-level
// tests (app/cli, app/trace).
#pragma once

#include <sstream>
#include <string>

#include "app/analyze/analyze.hpp"
#include "app/cli/commands.hpp"

namespace jamsim::test {

struct Ran {
  int status;
  std::string out;
  std::string err;
};

template <class Command>
Ran captured(const Command& command) {
  std::ostringstream out, err;
  const int status = command(out, err);
  return Ran{status, out.str(), err.str()};
}

inline Ran run(const RunCommand& cmd) {
  return captured([&](std::ostream& out, std::ostream& err) { return run_command(cmd, out, err); });
}

inline Ran validate(const std::string& path) {
  return captured(
      [&](std::ostream& out, std::ostream& err) { return validate_command(path, out, err); });
}

inline Ran trace(const TraceCommand& cmd) {
  return captured(
      [&](std::ostream& out, std::ostream& err) { return trace_command(cmd, out, err); });
}

inline Ran analyze(const AnalyzeCommand& cmd) {
  return captured(
      [&](std::ostream& out, std::ostream& err) { return analyze_command(cmd, out, err); });
}

}  // namespace jamsim::test
