#include "app/trace/trace_diff.hpp"

#include <fmt/format.h>

#include <array>
#include <deque>
#include <limits>
#include <tuple>
#include <utility>

namespace jamsim {
namespace {

using Json = TraceRecord::Json;

constexpr std::size_t kListedFields = 20;
constexpr std::size_t kKeptJams = 1024;

// Where a record falls within its step (MODEL.md section 5), so that of two records at one place
// in the traces, the earlier is the one the other trace lacks.
int phase_of(const TraceRecord& r) {
  const std::string& t = r.type();
  if (t == "peer") return 0;
  if (t == "decision") return r.string_or("player", "") == "defender" ? 3 : 1;
  if (t == "jam") return 2;
  if (t == "recover") return 4;
  if (t == "step") return 5;
  if (t == "summary") return 7;
  return 6;
}

std::string opponent_of(const std::string& player) {
  return player == "attacker" ? "defender" : "attacker";
}

DecisionInput input(DecisionInput::What what, RecordRef record) {
  DecisionInput in;
  in.what = what;
  in.record = std::move(record);
  return in;
}

std::size_t slot(const std::string& player) {
  return player == "defender" ? 1 : 0;
}

RecordRef ref_of(const TraceRecord& r, LinePair lines) {
  return RecordRef{r.type(), r.integer_or("k", 0),
                   r.type() == "decision" ? r.string_or("player", "") : std::string(), lines};
}

// The step fields that are a player's action (and its cost); the rest are its outcome.
int actor_of_step_field(const std::string& path) {
  const std::string name = path.substr(0, path.find_first_of(".["));
  if (name == "normal" || name == "strong" || name == "normal_nodes" || name == "strong_nodes" ||
      name == "spent_A")
    return 0;
  if (name == "recover" || name == "spent_D") return 1;
  return -1;
}

// A decision as the walk keeps it: its reference, its record (for the plan) and what it read.
struct Kept {
  DecisionRef ref;
  Json record;
  std::vector<DecisionInput> inputs;
};

class Walk {
 public:
  Walk(const std::string& a, const std::string& b) : a_(a), b_(b) {
    result_.path_a = a;
    result_.path_b = b;
  }

  TraceDiff run() {
    compare_headers();
    for (;;) {
      auto ra = a_.next();
      auto rb = b_.next();
      if (!ra && !rb) break;
      if (!ra || !rb) {
        ended(ra, rb);
        break;
      }
      if (!same_place(*ra, *rb)) {
        missing(*ra, *rb);
        break;
      }
      std::size_t more = 0;
      auto fields = field_differences(ra->type(), ra->json(), rb->json(), kListedFields, more);
      if (!fields.empty()) {
        differing(*ra, *rb, std::move(fields), more);
        break;
      }
      observe(*ra, LinePair{ra->line(), rb->line()});
      ++result_.records;
    }
    for (const auto* reader : {&a_, &b_})
      for (const std::string& w : reader->warnings()) result_.warnings.push_back(w);
    return std::move(result_);
  }

 private:
  void compare_headers() {
    const auto ha = a_.next();
    const auto hb = b_.next();
    // The reader refuses a trace whose first record is not a header.
    Json ja = ha->json();
    Json jb = hb->json();
    for (Json* j : {&ja, &jb})
      if (!j->contains("format")) (*j)["format"] = 1;
    std::size_t more = 0;
    result_.header = field_differences("header", ja, jb, 1000, more);
    const std::string va = ha->string_or("jamsim", "?");
    const std::string vb = hb->string_or("jamsim", "?");
    if (va != vb)
      result_.notes.push_back(
          fmt::format("A was written by jamsim {}, B by jamsim {} (not compared)", va, vb));
    for (const FieldDifference& d : result_.header) header_fields_.push_back(d.field);
  }

  static bool same_place(const TraceRecord& a, const TraceRecord& b) {
    return a.type() == b.type() && a.integer_or("k", 0) == b.integer_or("k", 0) &&
           phase_of(a) == phase_of(b);
  }

  // Remembers what a later decision may have read.
  void observe(const TraceRecord& r, LinePair lines) {
    const std::string& t = r.type();
    const std::int64_t k = r.integer_or("k", 0);
    if (t == "step") {
      last_step_ = RecordRef{"step", k, "", lines};
    } else if (t == "jam") {
      if (jams_k_ != k) jams_.clear();
      jams_k_ = k;
      // One per edge whose jamming changed; an edited trace may repeat them: keep a bounded few.
      if (jams_.size() < kKeptJams) jams_.push_back(lines);
    } else if (t == "decision") {
      const std::string player = r.string_or("player", "");
      if (player != "attacker" && player != "defender") return;
      auto& kept = decisions_[slot(player)];
      kept.push_back(Kept{decision_ref(r, lines), r.json(), inputs_of(player, k)});
      if (kept.size() > 2) kept.pop_front();
    }
  }

  static DecisionRef decision_ref(const TraceRecord& r, LinePair lines) {
    DecisionRef d;
    d.player = r.string_or("player", "");
    d.k = r.integer_or("k", 0);
    d.commit_end = d.k;
    if (r.has("commit") && r.at("commit").size() == 2)
      d.commit_end = r.at("commit")[1].get<std::int64_t>();
    d.lines = lines;
    return d;
  }

  // The latest kept decision of `player` made at or before `k` (before it when `strictly`).
  const Kept* latest(const std::string& player, std::int64_t k, bool strictly) const {
    const auto& kept = decisions_[slot(player)];
    for (auto it = kept.rbegin(); it != kept.rend(); ++it)
      if (strictly ? it->ref.k < k : it->ref.k <= k) return &*it;
    return nullptr;
  }

  // The decision whose commitment covers step k, if any.
  const Kept* covering(const std::string& player, std::int64_t k) const {
    const Kept* d = latest(player, k, false);
    return d != nullptr && d->ref.commit_end >= k ? d : nullptr;
  }

  DecisionInput parameters() const {
    DecisionInput in = input(DecisionInput::What::parameters, RecordRef{"header", 0, "", {1, 1}});
    in.differs = !header_fields_.empty();
    in.fields = header_fields_;
    return in;
  }

  DecisionInput state_before(std::int64_t k) const {
    DecisionInput in = input(DecisionInput::What::state, RecordRef{"header", 0, "", {1, 1}});
    if (k == 0) {
      in.note = "x0 is X[0]; nothing is spent before step 0";
      for (const std::string& f : header_fields_)
        if (f == "x0" || f.rfind("x0[", 0) == 0) {
          in.differs = true;
          in.fields.push_back(f);
        }
    } else if (k == std::numeric_limits<std::int64_t>::min()) {
      in.note = "no step precedes it";  // an edited trace: k - 1 does not exist
    } else if (last_step_ && last_step_->k == k - 1) {
      in.record = *last_step_;
    } else {
      in.record = RecordRef{"step", k - 1, "", {}};
      in.note = fmt::format("no step record of k={} precedes it", k - 1);
    }
    return in;
  }

  static DecisionInput decision_input(DecisionInput::What what, const Kept* d,
                                      const std::string& none) {
    DecisionInput in = input(what, RecordRef{"decision", 0, "", {}});
    if (d == nullptr) {
      in.note = none;
      return in;
    }
    in.record = RecordRef{"decision", d->ref.k, d->ref.player, d->ref.lines};
    in.note = fmt::format("commit [{}, {}]", d->ref.k, d->ref.commit_end);
    return in;
  }

  // What a decision of `player` at `k` reads (MODEL.md section 6), as the records before it.
  std::vector<DecisionInput> inputs_of(const std::string& player, std::int64_t k) const {
    std::vector<DecisionInput> inputs{parameters(), state_before(k)};
    const std::string q = opponent_of(player);
    const Kept* seen = latest(q, k, true);
    if (seen != nullptr && seen->ref.commit_end < k) seen = nullptr;
    inputs.push_back(decision_input(
        DecisionInput::What::commitments, seen,
        fmt::format("none: no commitment of the {} made before {} reaches it", q, k)));
    if (player != "defender") return inputs;
    const Kept* move = covering("attacker", k);
    if (move != seen)
      inputs.push_back(decision_input(
          DecisionInput::What::attacker_move, move,
          fmt::format("none: no decision of the attacker commits it at {} (it does nothing)", k)));
    DecisionInput jams = input(DecisionInput::What::attacker_jams, RecordRef{"jam", k, "", {}});
    if (jams_k_ == k && !jams_.empty()) {
      jams.record.lines = jams_.front();
      for (std::size_t i = 1; i < jams_.size(); ++i) {
        jams.more_lines_a.push_back(jams_[i].a);
        jams.more_lines_b.push_back(jams_[i].b);
      }
    } else {
      jams.note = fmt::format("none: the attacker's jamming did not change at {}", k);
    }
    inputs.push_back(std::move(jams));
    return inputs;
  }

  static void mark_earliest(Cause& c) {
    for (std::size_t i = 0; i < c.inputs.size(); ++i)
      if (c.inputs[i].differs) {
        c.earliest_differing_input = i;
        return;
      }
  }

  Cause decision_cause(const TraceRecord& r, LinePair lines) const {
    Cause c;
    c.kind = Cause::Kind::decision;
    c.player = r.string_or("player", "");
    c.decision = decision_ref(r, lines);
    c.inputs = inputs_of(c.player, c.decision->k);
    mark_earliest(c);
    return c;
  }

  Cause action_cause(const std::string& player, std::int64_t k) const {
    Cause c;
    c.kind = Cause::Kind::action;
    c.player = player;
    if (const Kept* d = covering(player, k)) {
      c.decision = d->ref;
      const Json& plan = d->record.contains("plan") ? d->record["plan"] : Json();
      // In unsigned arithmetic: k >= d->ref.k, and any two steps of an edited trace may be far
      // apart.
      const auto i = static_cast<std::uint64_t>(k) - static_cast<std::uint64_t>(d->ref.k);
      if (plan.is_array() && i < plan.size()) c.decision->planned = plan[i];
      c.inputs = d->inputs;
    }
    mark_earliest(c);
    return c;
  }

  Cause outcome_cause(std::int64_t k) const {
    Cause c;
    c.kind = Cause::Kind::outcome;
    c.inputs = {parameters(), state_before(k)};
    c.inputs.push_back(decision_input(DecisionInput::What::attacker_move, covering("attacker", k),
                                      "none: the attacker does nothing at this step"));
    c.inputs.push_back(decision_input(DecisionInput::What::defender_move, covering("defender", k),
                                      "none: the defender does nothing at this step"));
    mark_earliest(c);
    return c;
  }

  // The causes of a record one trace has (or has differently) at step k.
  std::vector<Cause> causes_of(const TraceRecord& r, LinePair lines,
                               const std::vector<FieldDifference>& fields) const {
    const std::string& t = r.type();
    const std::int64_t k = r.integer_or("k", 0);
    if (t == "decision") return {decision_cause(r, lines)};
    if (t == "jam") return {action_cause("attacker", k)};
    if (t == "recover") return {action_cause("defender", k)};
    if (t != "step") return {};
    std::array<bool, 2> acted{};
    for (const FieldDifference& d : fields)
      if (const int who = actor_of_step_field(d.field); who >= 0)
        acted[static_cast<std::size_t>(who)] = true;
    std::vector<Cause> causes;
    if (acted[0]) causes.push_back(action_cause("attacker", k));
    if (acted[1]) causes.push_back(action_cause("defender", k));
    if (causes.empty()) causes.push_back(outcome_cause(k));
    return causes;
  }

  void differing(const TraceRecord& a, const TraceRecord& b, std::vector<FieldDifference> fields,
                 std::size_t more) {
    Divergence d;
    d.kind = Divergence::Kind::fields;
    d.lines = {a.line(), b.line()};
    d.a = ref_of(a, d.lines);
    d.b = ref_of(b, d.lines);
    d.fields = std::move(fields);
    d.more_fields = more;
    d.causes = causes_of(a, d.lines, d.fields);
    result_.first = std::move(d);
  }

  void missing(const TraceRecord& a, const TraceRecord& b) {
    Divergence d;
    d.kind = Divergence::Kind::missing;
    d.lines = {a.line(), b.line()};
    d.a = ref_of(a, {a.line(), 0});
    d.b = ref_of(b, {0, b.line()});
    const bool a_first = std::make_tuple(a.integer_or("k", 0), phase_of(a)) <
                         std::make_tuple(b.integer_or("k", 0), phase_of(b));
    const TraceRecord& extra = a_first ? a : b;
    d.missing_from = a_first ? 'B' : 'A';
    const LinePair lines = a_first ? LinePair{a.line(), 0} : LinePair{0, b.line()};
    // A step record one trace lacks is no player's doing: only the decisions and actions have one.
    if (extra.type() != "step") d.causes = causes_of(extra, lines, {});
    result_.first = std::move(d);
  }

  void ended(const std::optional<TraceRecord>& a, const std::optional<TraceRecord>& b) {
    Divergence d;
    d.kind = Divergence::Kind::ended;
    if (a) {
      d.lines = {a->line(), 0};
      d.a = ref_of(*a, d.lines);
      d.missing_from = 'B';
    } else {
      d.lines = {0, b->line()};
      d.b = ref_of(*b, d.lines);
      d.missing_from = 'A';
    }
    result_.first = std::move(d);
  }

  TraceReader a_;
  TraceReader b_;
  TraceDiff result_;
  std::vector<std::string> header_fields_;
  std::optional<RecordRef> last_step_;
  std::int64_t jams_k_ = -1;
  std::vector<LinePair> jams_;
  std::array<std::deque<Kept>, 2> decisions_;
};

}  // namespace

TraceDiff diff_traces(const std::string& path_a, const std::string& path_b) {
  return Walk(path_a, path_b).run();
}

}  // namespace jamsim
