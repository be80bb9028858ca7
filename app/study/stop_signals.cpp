#include "app/study/stop_signals.hpp"

#include <atomic>
#include <csignal>

namespace jamsim::study {

namespace {

std::atomic<int> received{0};
static_assert(std::atomic<int>::is_always_lock_free,
              "the handler may only touch a lock-free atomic");
struct sigaction previous_int {};
struct sigaction previous_term {};

extern "C" void on_stop_signal(int signo) {
  int none = 0;
  if (received.compare_exchange_strong(none, signo)) return;
  // A second signal: die of it, as without a handler (signal and raise are async-signal-safe).
  std::signal(signo, SIG_DFL);
  std::raise(signo);
}

}  // namespace

StopSignals::StopSignals() {
  received.store(0);
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

bool StopSignals::requested() const {
  return received.load() != 0;
}

int StopSignals::signal() const {
  return received.load();
}

}  // namespace jamsim::study
