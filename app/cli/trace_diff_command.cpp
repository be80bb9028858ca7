// `jamsim trace diff A B`: the first record where two traces diverge and the decisions behind it
// (the finder is app/trace/trace_diff, which the viewer shares; this file only prints).
#include "app/cli/commands.hpp"
#include "app/trace/trace_diff.hpp"
#include "app/trace/trace_diff_report.hpp"

namespace jamsim {

int trace_diff_command(const TraceDiffCommand& cmd, std::ostream& out, std::ostream& err) {
  TraceDiff diff;
  try {
    diff = diff_traces(cmd.a, cmd.b);
  } catch (const TraceInputError& e) {
    err << e.what() << "\n";
    return exit_status(e);
  }
  for (const std::string& w : diff.warnings) err << w << "\n";
  if (cmd.json)
    out << trace_diff_json(diff).dump() << "\n";
  else
    print_trace_diff(diff, out);
  // Like diff(1): 1 says "they differ", not a failure of jamsim.
  return diff.same() ? kExitOk : 1;
}

}  // namespace jamsim
