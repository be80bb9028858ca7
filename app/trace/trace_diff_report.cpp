#include "app/trace/trace_diff_report.hpp"

#include <fmt/format.h>

namespace jamsim {
namespace {

using Json = TraceRecord::Json;

std::string shown(const Json& v) {
  constexpr std::size_t kMax = 200;
  std::string text = v.dump();
  if (text.size() > kMax) text = text.substr(0, kMax) + "...";
  return text;
}

std::string shown(const std::optional<Json>& v) {
  return v ? shown(*v) : "(absent)";
}

std::string shown_list(const std::vector<Json>& items) {
  return shown(Json(items));
}

std::string lines_of(const LinePair& l) {
  const auto one = [](int line) { return line > 0 ? fmt::format("line {}", line) : "none"; };
  if (l.a == l.b) return fmt::format("line {} in A and B", l.a);
  return fmt::format("A {}, B {}", one(l.a), one(l.b));
}

std::string record_of(const RecordRef& r) {
  if (r.type == "header") return "the header";
  if (r.type == "decision") return fmt::format("the {}'s decision at k={}", r.player, r.k);
  return fmt::format("{} k={}", r.type, r.k);
}

std::string input_label(const DecisionInput& in, std::int64_t k, const std::string& player) {
  const std::string q = player == "attacker" ? "defender" : "attacker";
  switch (in.what) {
    case DecisionInput::What::parameters:
      return "the parameters (scenario facts, schedules, horizons, energies)";
    case DecisionInput::What::state:
      return fmt::format("the state X[{}] and the energies spent before {}", k, k);
    case DecisionInput::What::commitments:
      return fmt::format("the {}'s commitments known at {}", q, k);
    case DecisionInput::What::attacker_move:
      return fmt::format("the attacker's action at {}", k);
    case DecisionInput::What::attacker_jams:
      return fmt::format("the attacker's jamming at {}", k);
    case DecisionInput::What::defender_move:
      return fmt::format("the defender's action at {}", k);
  }
  return "";
}

std::string what_name(DecisionInput::What w) {
  switch (w) {
    case DecisionInput::What::parameters:
      return "parameters";
    case DecisionInput::What::state:
      return "state";
    case DecisionInput::What::commitments:
      return "commitments";
    case DecisionInput::What::attacker_move:
      return "attacker_move";
    case DecisionInput::What::attacker_jams:
      return "attacker_jams";
    case DecisionInput::What::defender_move:
      return "defender_move";
  }
  return "";
}

std::string jam_lines(const DecisionInput& in) {
  std::string a = std::to_string(in.record.lines.a);
  std::string b = std::to_string(in.record.lines.b);
  for (const int l : in.more_lines_a) a += fmt::format(", {}", l);
  for (const int l : in.more_lines_b) b += fmt::format(", {}", l);
  return fmt::format("A lines {}; B lines {}", a, b);
}

void print_fields(const std::vector<FieldDifference>& fields, std::size_t more, std::ostream& out) {
  for (const FieldDifference& d : fields) {
    if (d.is_set)
      out << fmt::format("  {}: only in A {}, only in B {} (A {}, B {})\n", d.field,
                         shown_list(d.only_a), shown_list(d.only_b), shown(d.a), shown(d.b));
    else
      out << fmt::format("  {}: A {}, B {}\n", d.field, shown(d.a), shown(d.b));
  }
  if (more > 0) out << fmt::format("  ... and {} more\n", more);
}

void print_inputs(const Cause& c, std::int64_t k, std::ostream& out) {
  for (std::size_t i = 0; i < c.inputs.size(); ++i) {
    const DecisionInput& in = c.inputs[i];
    std::string where;
    if (in.what == DecisionInput::What::attacker_jams && in.note.empty())
      where = fmt::format("jam records of k={} ({})", k, jam_lines(in));
    else if (in.record.lines.a > 0 || in.record.lines.b > 0)
      where = fmt::format("{} ({})", record_of(in.record), lines_of(in.record.lines));
    std::string text = where;
    if (!in.note.empty()) text += (text.empty() ? "" : ", ") + in.note;
    if (in.record.lines.a > 0 || in.record.lines.b > 0)
      text += in.differs ? ": differs (" + fmt::format("{}", fmt::join(in.fields, ", ")) + ")"
                         : ": agrees";
    if (c.earliest_differing_input == i) text += "  <- the earliest differing input";
    out << fmt::format("    - {}: {}\n", input_label(in, k, c.player), text);
  }
}

void print_verdict(const Cause& c, std::ostream& out) {
  if (c.earliest_differing_input) {
    const DecisionInput& in = c.inputs[*c.earliest_differing_input];
    out << fmt::format("  its inputs already differed: the earliest is {} ({}): {}\n",
                       record_of(in.record), lines_of(in.record.lines), fmt::join(in.fields, ", "));
  } else {
    out << "  its inputs agree: the same records gave a different decision (a different "
           "strategy or planner setting not recorded in the trace, another jamsim, or an edited "
           "trace)\n";
  }
}

void print_cause(const Cause& c, std::int64_t k, std::ostream& out) {
  if (c.kind == Cause::Kind::decision) {
    out << fmt::format("the divergence is in a decision itself: {} ({})\n",
                       record_of(RecordRef{"decision", c.decision->k, c.player, {}}),
                       lines_of(c.decision->lines));
    out << "  it read:\n";
    print_inputs(c, c.decision->k, out);
    print_verdict(c, out);
    return;
  }
  if (c.kind == Cause::Kind::outcome) {
    out << fmt::format(
        "both players' actions at k={} agree: the difference arises after them (the link layer "
        "settling E_k, the swarm's update to X[k+1], or the metrics); the step read:\n",
        k);
    print_inputs(c, k, out);
    return;
  }
  out << fmt::format("the {}'s action at k={} differs\n", c.player, k);
  if (!c.decision) {
    out << fmt::format(
        "  no decision of the {} commits it at k={} (before its first decision, or after its "
        "last commitment ends, it does nothing)\n",
        c.player, k);
    return;
  }
  const DecisionRef& d = *c.decision;
  out << fmt::format("  its commitment: {} ({}), commit [{}, {}]",
                     record_of(RecordRef{"decision", d.k, d.player, {}}), lines_of(d.lines), d.k,
                     d.commit_end);
  if (d.planned) out << ", planned for k=" << k << ": " << shown(*d.planned);
  out << "\n  that decision agrees in both traces; it read:\n";
  print_inputs(c, d.k, out);
}

void print_divergence(const Divergence& d, std::ostream& out) {
  const auto side = [](const std::optional<RecordRef>& r, int line) {
    return r ? fmt::format("line {}: {}", line, record_of(*r)) : std::string("no more records");
  };
  out << fmt::format("first record that differs: A {}; B {}\n", side(d.a, d.lines.a),
                     side(d.b, d.lines.b));
  if (d.kind == Divergence::Kind::ended) {
    out << fmt::format("  {} ends here: {} has more records\n", d.missing_from,
                       d.missing_from == 'A' ? 'B' : 'A');
  } else if (d.kind == Divergence::Kind::missing) {
    const RecordRef& extra = d.missing_from == 'B' ? *d.a : *d.b;
    out << fmt::format("  {} has no {} here ({} has one)\n", d.missing_from, record_of(extra),
                       d.missing_from == 'B' ? 'A' : 'B');
  }
  print_fields(d.fields, d.more_fields, out);
  const std::int64_t k = d.missing_from == 'A' && d.b ? d.b->k : (d.a ? d.a->k : 0);
  for (const Cause& c : d.causes) print_cause(c, k, out);
}

Json field_json(const FieldDifference& d) {
  Json j;
  j["field"] = d.field;
  if (d.a) j["a"] = *d.a;
  if (d.b) j["b"] = *d.b;
  if (d.is_set) {
    j["only_a"] = d.only_a;
    j["only_b"] = d.only_b;
  }
  return j;
}

Json fields_json(const std::vector<FieldDifference>& fields) {
  Json list = Json::array();
  for (const FieldDifference& d : fields) list.push_back(field_json(d));
  return list;
}

Json record_json(const RecordRef& r) {
  Json j{{"type", r.type}, {"k", r.k}};
  if (!r.player.empty()) j["player"] = r.player;
  j["line_a"] = r.lines.a;
  j["line_b"] = r.lines.b;
  return j;
}

Json cause_json(const Cause& c) {
  static const char* kKinds[] = {"decision", "action", "outcome"};
  Json j{{"kind", kKinds[static_cast<int>(c.kind)]}};
  if (!c.player.empty()) j["player"] = c.player;
  if (c.decision) {
    const DecisionRef& d = *c.decision;
    j["decision"] = {{"player", d.player},
                     {"k", d.k},
                     {"commit", {d.k, d.commit_end}},
                     {"line_a", d.lines.a},
                     {"line_b", d.lines.b}};
    if (d.planned) j["decision"]["planned"] = *d.planned;
  }
  Json inputs = Json::array();
  for (const DecisionInput& in : c.inputs) {
    Json i{{"what", what_name(in.what)}};
    if (in.record.lines.a > 0 || in.record.lines.b > 0) i["record"] = record_json(in.record);
    if (!in.more_lines_a.empty()) i["more_lines_a"] = in.more_lines_a;
    if (!in.more_lines_b.empty()) i["more_lines_b"] = in.more_lines_b;
    i["differs"] = in.differs;
    if (!in.fields.empty()) i["fields"] = in.fields;
    if (!in.note.empty()) i["note"] = in.note;
    inputs.push_back(i);
  }
  j["inputs"] = inputs;
  j["earliest_differing_input"] =
      c.earliest_differing_input ? Json(*c.earliest_differing_input) : Json();
  return j;
}

Json divergence_json(const Divergence& d) {
  static const char* kKinds[] = {"fields", "missing", "ended"};
  Json j{{"kind", kKinds[static_cast<int>(d.kind)]}, {"line_a", d.lines.a}, {"line_b", d.lines.b}};
  j["a"] = d.a ? record_json(*d.a) : Json();
  j["b"] = d.b ? record_json(*d.b) : Json();
  if (d.missing_from != 0) j["missing_from"] = std::string(1, d.missing_from);
  j["fields"] = fields_json(d.fields);
  if (d.more_fields > 0) j["more_fields"] = d.more_fields;
  Json causes = Json::array();
  for (const Cause& c : d.causes) causes.push_back(cause_json(c));
  j["causes"] = causes;
  return j;
}

}  // namespace

void print_trace_diff(const TraceDiff& diff, std::ostream& out) {
  out << "A: " << diff.path_a << "\nB: " << diff.path_b << "\n";
  for (const std::string& n : diff.notes) out << "note: " << n << "\n";
  if (diff.same()) {
    out << fmt::format(
        "the traces agree ({} records after the header; the command line, the scenario path, "
        "jamsim's version and wall times are not compared)\n",
        diff.records);
    return;
  }
  if (!diff.header.empty()) {
    out << "the traces differ at line 1, the header: its scenario facts differ\n";
    print_fields(diff.header, 0, out);
  }
  if (diff.first)
    print_divergence(*diff.first, out);
  else
    out << fmt::format("every record after the header agrees ({} records)\n", diff.records);
}

TraceRecord::Json trace_diff_json(const TraceDiff& diff) {
  Json j{{"a", diff.path_a}, {"b", diff.path_b}, {"same", diff.same()}};
  j["header"] = fields_json(diff.header);
  j["records_equal"] = diff.records;
  j["divergence"] = diff.first ? divergence_json(*diff.first) : Json();
  j["notes"] = diff.notes;
  j["warnings"] = diff.warnings;
  return j;
}

}  // namespace jamsim
