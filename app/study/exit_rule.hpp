// The exit status of `jamsim sweep` once its runs are done (issue 17, docs/studies.md): 0 when
// every run is ok or invalid, 3 when some failed, 128 + the signal's number when SIGINT or
// SIGTERM stopped it first (the shell's convention: 130, 143). A bad study file (2) and an
// internal error (1) are reported before, by the caller.
#pragma once

#include <cstdint>

#include "app/errors/exit_status.hpp"

namespace jamsim::study {

constexpr int study_exit_status(std::int64_t failed, int stop_signal) {
  if (stop_signal != 0) return 128 + stop_signal;
  return failed > 0 ? kExitRunFailed : kExitOk;
}

}  // namespace jamsim::study
