// SIGINT and SIGTERM during a study (docs/studies.md, "Stopping and resuming"): the first stops
// handing out runs (the runs in flight finish and write their rows, then the command exits with
// 128 + the signal's number); a second of either kills the process at once, as the default
// disposition would. Either way `--resume` completes the study. One instance at a time; the
// handlers in place before are restored when it goes.
#pragma once

namespace jamsim::study {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  bool requested() const;
  int signal() const;  // the first signal received, 0 if none
};

}  // namespace jamsim::study
