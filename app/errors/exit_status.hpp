// The process exit statuses of every jamsim command (README's list): 0 ok, 2 bad input (nothing
// written), 3 a run that started and failed (its trace is kept), 1 internal error or an output that
// could not be written.
#pragma once

#include "players/error.hpp"

namespace jamsim {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;
// The run started and stopped on an error (a peer failed under `on_error: abort`, a decision in
// mid-run went over planner.node_limit): the trace is kept and ends with the error and summary.
inline constexpr int kExitRunFailed = 3;

// The one mapping of an error's kind to the exit status: main and every command use it.
constexpr int exit_status(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::bad_input:
      return kExitBadInput;
    case ErrorKind::run_failed:
      return kExitRunFailed;
  }
  return kExitInternal;
}
inline int exit_status(const Error& e) {
  return exit_status(e.kind());
}

}  // namespace jamsim
