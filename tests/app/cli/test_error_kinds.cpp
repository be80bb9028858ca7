// Every error jamsim reports derives from one base whose kind, not the command that caught it,
// decides the exit status: the README's exit-code promise is kept by one function.
#include <gtest/gtest.h>

#include <string>

#include "app/errors/exit_status.hpp"
#include "app/errors/input_error.hpp"
#include "app/run/simulation.hpp"
#include "app/scenario/scenario.hpp"
#include "app/trace/trace_record.hpp"
#include "players/search/rolling_horizon.hpp"
#include "players/strategies/peer_channel.hpp"

namespace jamsim {
namespace {

int status_of(const Error& e) {
  return exit_status(e);
}

TEST(ErrorKinds, ErrorsMapToTheirExitStatusInOnePlace) {
  // The loader's own InputError (one built here trips gcc's -Wrestrict on the folded strings).
  try {
    (void)load_scenario(std::string(JAMSIM_SOURCE_DIR) + "/no-such-scenario.yaml");
    ADD_FAILURE() << "a missing scenario file loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(status_of(e), kExitBadInput);
  }
  EXPECT_EQ(status_of(UnsupportedError("not built yet")), kExitBadInput);
  EXPECT_EQ(status_of(TraceInputError("t.jsonl:1: bad")), kExitBadInput);
  // A limit passed in mid-run and a failed peer stop a run that started: its trace is kept.
  EXPECT_EQ(status_of(PlannerLimitError("too many nodes")), kExitRunFailed);
  EXPECT_EQ(status_of(PeerError("attacker peer: closed", true)), kExitRunFailed);
  EXPECT_EQ(exit_status(ErrorKind::bad_input), kExitBadInput);
  EXPECT_EQ(exit_status(ErrorKind::run_failed), kExitRunFailed);
}

TEST(ErrorKinds, EveryReportedErrorIsCaughtByTheOneBase) {
  // main's last resort catches Error before std::exception, so no error type may bypass it.
  try {
    throw PeerError("swarm peer: silent", false);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::run_failed);
    EXPECT_STREQ(e.what(), "swarm peer: silent");
  }
}

}  // namespace
}  // namespace jamsim
