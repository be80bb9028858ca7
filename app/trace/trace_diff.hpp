// `jamsim trace diff A B` without the printing: the first record where two traces diverge, what
// differs, and the chain of decisions behind it (MODEL.md section 6: what a decision reads). Both
// traces are streamed through the one reader (trace_record); what is kept is bounded: per player
// its last two decisions (with the line numbers of what each one read), the last step record's
// lines and the jam records of the current step. The page of `jamsim view` reads the same result.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/trace/trace_record.hpp"

namespace jamsim {

// A record's line in each trace (0: the trace has no such record).
struct LinePair {
  int a = 0;
  int b = 0;
};

// One field that differs, by its path ("attacker.kappa", "plan[2].normal", "x[3]"). A value is
// absent when that trace's record lacks the field. For an edge or node list, only_a and only_b
// hold the elements found in one list only.
struct FieldDifference {
  std::string field;
  std::optional<TraceRecord::Json> a;
  std::optional<TraceRecord::Json> b;
  bool is_set = false;  // an edge or node list: only_a and only_b are meaningful
  std::vector<TraceRecord::Json> only_a;
  std::vector<TraceRecord::Json> only_b;
};

// A record as both traces hold it: type, step, player (decisions), lines.
struct RecordRef {
  std::string type;
  std::int64_t k = 0;
  std::string player;  // decisions only
  LinePair lines;
};

// A decision as the diff kept it: its commitment and, for the decision behind an action, what it
// planned for the step.
struct DecisionRef {
  std::string player;
  std::int64_t k = 0;
  std::int64_t commit_end = 0;
  LinePair lines;
  std::optional<TraceRecord::Json> planned;  // the plan's entry for the differing step, if any
};

// One thing a decision read (MODEL.md section 6), as a record both traces hold.
struct DecisionInput {
  enum class What {
    parameters,     // the header: the scenario facts, both schedules, horizons, energies
    state,          // X[k] and the energies spent before k: the step record of k - 1 (header at 0)
    commitments,    // the opponent's decision whose commitment reaches k (made before k)
    attacker_move,  // the defender (and an outcome): the attacker's decision committing step k
    attacker_jams,  // the defender only: the jam records of step k
    defender_move,  // an outcome only: the defender's decision committing its action at k
  };
  What what;
  RecordRef record;
  std::vector<int> more_lines_a;  // attacker_jams: every jam record's line beyond the first
  std::vector<int> more_lines_b;
  bool differs = false;
  std::vector<std::string> fields;  // what differs in it (the header's fields)
  std::string note;                 // e.g. "none: the defender has no commitment reaching k"
};

// Why the divergent record differs, seen from the players.
struct Cause {
  enum class Kind {
    decision,  // the divergent record is a decision: its plan (or value, ...) differs
    action,    // a player's action at k differs: `decision` is the commitment behind it
    outcome,   // both players' actions agree: the link layer, the swarm or the metrics differ
  };
  Kind kind = Kind::outcome;
  std::string player;                   // decision, action: whose
  std::optional<DecisionRef> decision;  // decision: it; action, outcome: the commitment
  std::vector<DecisionInput> inputs;    // what that decision read
  std::optional<std::size_t> earliest_differing_input;  // index in inputs
};

// The first place the traces' records differ (after the header).
struct Divergence {
  enum class Kind {
    fields,   // the same type of record at the same step: some fields differ
    missing,  // a record one trace has where the other has a later one (or ends)
    ended,    // one trace ends: the other has more records
  };
  Kind kind = Kind::fields;
  LinePair lines;
  std::optional<RecordRef> a;  // the record in A (absent when A ended)
  std::optional<RecordRef> b;
  char missing_from = 0;  // missing, ended: 'A' or 'B', the trace without the record
  std::vector<FieldDifference> fields;
  std::size_t more_fields = 0;  // differences beyond those listed
  std::vector<Cause> causes;
};

struct TraceDiff {
  std::string path_a;
  std::string path_b;
  // Scenario facts of the headers that differ (line 1): empty when they agree on every field but
  // the command line, the scenario path and jamsim's version.
  std::vector<FieldDifference> header;
  std::optional<Divergence> first;    // the first record after the header that differs
  std::vector<std::string> notes;     // what was ignored but is worth saying (versions)
  std::vector<std::string> warnings;  // the readers' warnings (an incomplete trace)
  int records = 0;                    // records compared equal before the divergence (or in all)

  bool same() const { return header.empty() && !first; }
};

// Fields that never count as a difference: where and how a run was started, and wall time.
bool ignored_in_diff(const std::string& type, const std::string& field);

// Compares two traces. Throws TraceInputError ("FILE:LINE: FIELD: message") when either is not a
// readable trace; records after the first divergence are not read.
TraceDiff diff_traces(const std::string& path_a, const std::string& path_b);

// The differences between two values of the same field, at most `limit` of them (the count of the
// rest is added to `more`).
std::vector<FieldDifference> field_differences(const std::string& type, const TraceRecord::Json& a,
                                               const TraceRecord::Json& b, std::size_t limit,
                                               std::size_t& more);

}  // namespace jamsim
