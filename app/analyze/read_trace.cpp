// The trace reader of `jamsim analyze`: the records of the shared reader (app/trace/trace_record)
// into a Run for this scenario.
#include "app/analyze/read_trace.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <limits>
#include <ostream>
#include <stdexcept>

#include "app/trace/recorder.hpp"
#include "app/trace/trace_record.hpp"

namespace jamsim::analysis {
namespace {

// Bad trace input, reported like a scenario error (exit status 2): the shared reader's error, so
// `analyze --trace` and `jamsim trace` refuse a line alike.
using TraceError = TraceInputError;

EdgeSet set_of(const Json& list, int limit, const std::string& where) {
  if (!list.is_array()) throw TraceError(where + ": expected a list of indices");
  EdgeSet m(limit);
  for (const Json& item : list) {
    if (!item.is_number_integer()) throw TraceError(where + ": expected integer indices");
    const auto i = item.get<std::int64_t>();
    if (i < 0 || i >= limit)
      throw TraceError(where + ": index " + std::to_string(i) + " out of range");
    m.set(static_cast<int>(i));
  }
  return m;
}

// A count read as an int: a value that does not fit is bad input; one that fits but is wrong is
// left to the trace checks, which report it loudly.
int int_field(const TraceRecord& r, const std::string& field) {
  const std::int64_t v = r.integer(field);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    r.fail(field, "out of range");
  return static_cast<int>(v);
}

StepRow parse_step(const TraceRecord& r, const GameSpec& g, const std::string& where) {
  StepRow row;
  const int m = g.graph.edge_count();
  const int n = g.graph.agents();
  row.k = r.integer("k");
  row.attack.normal = set_of(r.at("normal"), m, where + ": normal");
  row.attack.strong = set_of(r.at("strong"), m, where + ": strong");
  if (g.mode == AttackMode::node) {
    row.attack.normal_nodes = set_of(r.at("normal_nodes"), n, where + ": normal_nodes");
    row.attack.strong_nodes = set_of(r.at("strong_nodes"), n, where + ": strong_nodes");
  }
  row.recover = set_of(r.at("recover"), m, where + ": recover");
  // A step lists `active`, or past 64 edges the edges `down` (docs/trace.md): either reads.
  if (r.has("active") || !r.has("down"))
    row.active = set_of(r.at("active"), m, where + ": active");
  else
    row.active = g.graph.all_edges() - set_of(r.at("down"), m, where + ": down");
  row.components = int_field(r, "components");
  row.spent_a = r.number("spent_A");
  row.spent_d = r.number("spent_D");
  row.supply_a = r.number("supply_A");
  row.supply_d = r.number("supply_D");
  row.wasted_d = r.number("wasted_D");
  return row;
}

std::optional<int> summary_count(const TraceRecord& r, const std::string& field) {
  if (!r.has(field)) return std::nullopt;
  return int_field(r, field);
}

void read_record(const TraceRecord& r, const Scenario& s, Run& run) {
  const GameSpec& g = *s.game;
  const std::string where = fmt::format("{}:{}", run.file, r.line());
  const std::string& type = r.type();
  if (type == "header") {
    Json edges = Json::array();
    for (const Edge& e : g.graph.edges()) edges.push_back({e.u, e.v});
    const std::string mode = to_string(g.mode);
    if (r.integer("agents") != g.graph.agents() || r.at("edges") != edges ||
        r.string_or("mode", "edge") != mode)
      throw TraceError(where + ": the trace was written for another graph or attack mode than " +
                       s.path);
    run.scenario_sha1 = r.string_or("scenario_sha1", "");
    run.sha1_matches = run.scenario_sha1 == sha1_hex(s.text);
  } else if (type == "step") {
    StepRow row = parse_step(r, g, where);
    if (row.k != static_cast<Step>(run.steps.size()))
      throw TraceError(
          fmt::format("{}: step {} where step {} was expected", where, row.k, run.steps.size()));
    run.steps.push_back(row);
  } else if (type == "summary") {
    run.has_summary = true;
    run.complete = r.boolean_or("complete", false);
    run.window = r.integer_or("window", 0);
    run.summary_clusters = summary_count(r, "clusters");
    run.state_groups = summary_count(r, "state_groups");
    if (r.has("state_group_members")) run.state_group_members = r.at("state_group_members");
    if (r.has("x_final")) run.x_final = r.at("x_final");
  } else if (type == "error") {
    run.errors.push_back(r.string_or("message", ""));
  }
}

// Reads a trace and checks that it belongs to the scenario's graph. Throws TraceError.
Run read_trace(const std::string& path, const Scenario& s) {
  Run run;
  run.file = path;
  TraceReader reader(path);
  while (const auto r = reader.next()) read_record(*r, s, run);
  run.warnings = reader.warnings();
  return run;
}

}  // namespace

std::optional<Run> load_run(const std::string& path, const Scenario& s, std::ostream& err) {
  try {
    return read_trace(path, s);
  } catch (const TraceError& e) {
    err << e.what() << "\n";
    return std::nullopt;
  }
}

}  // namespace jamsim::analysis
