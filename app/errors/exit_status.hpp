// The process exit statuses of every jamsim command (README's list): 0 ok, 2 bad input (nothing
// written), 3 a run that started and failed (its trace is kept), 1 internal error or an output that
// could not be written.
#pragma once

namespace jamsim {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;
// The run started and stopped on an error (a peer failed under `on_error: abort`, a decision in
// mid-run went over planner.node_limit): the trace is kept and ends with the error and summary.
inline constexpr int kExitRunFailed = 3;

}  // namespace jamsim
