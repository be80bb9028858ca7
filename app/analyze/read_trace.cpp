// The trace reader of `jamsim analyze`. The functions below are kept together, as they were in
// analyze.cpp, so that a rewrite of the trace reading replaces this file alone.
#include "app/analyze/read_trace.hpp"

#include <fmt/format.h>

#include <fstream>
#include <ostream>
#include <stdexcept>

#include "app/trace/recorder.hpp"

namespace jamsim::analysis {
namespace {

// Bad trace input, reported like a scenario error (exit status 2).
class TraceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

Mask mask_of(const Json& list, int limit, const std::string& where) {
  if (!list.is_array()) throw TraceError(where + ": expected a list of indices");
  Mask m = 0;
  for (const Json& item : list) {
    if (!item.is_number_integer()) throw TraceError(where + ": expected integer indices");
    const int i = item.get<int>();
    if (i < 0 || i >= limit)
      throw TraceError(where + ": index " + std::to_string(i) + " out of range");
    m |= bit(i);
  }
  return m;
}

StepRow parse_step(const Json& j, const GameSpec& g, const std::string& where) {
  StepRow r;
  const int m = g.graph.edge_count();
  const int n = g.graph.agents();
  r.k = j.at("k").get<Step>();
  r.attack.normal = mask_of(j.at("normal"), m, where + ": normal");
  r.attack.strong = mask_of(j.at("strong"), m, where + ": strong");
  if (g.mode == AttackMode::node) {
    r.attack.normal_nodes = mask_of(j.at("normal_nodes"), n, where + ": normal_nodes");
    r.attack.strong_nodes = mask_of(j.at("strong_nodes"), n, where + ": strong_nodes");
  }
  r.recover = mask_of(j.at("recover"), m, where + ": recover");
  r.active = mask_of(j.at("active"), m, where + ": active");
  r.components = j.at("components").get<int>();
  r.spent_a = j.at("spent_A").get<double>();
  r.spent_d = j.at("spent_D").get<double>();
  r.supply_a = j.at("supply_A").get<double>();
  r.supply_d = j.at("supply_D").get<double>();
  r.wasted_d = j.at("wasted_D").get<double>();
  return r;
}

// Reads a trace and checks that it belongs to the scenario's graph. Throws TraceError.
Run read_trace(const std::string& path, const Scenario& s) {
  std::ifstream in(path);
  if (!in) throw TraceError(path + ": cannot read file");
  const GameSpec& g = *s.game;
  Run run;
  run.file = path;
  bool has_header = false;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::string where = fmt::format("{}:{}", path, number);
    Json j;
    try {
      j = Json::parse(line);
    } catch (const Json::parse_error& e) {
      throw TraceError(where + ": not a JSON object: " + e.what());
    }
    if (!j.is_object() || !j.contains("type") || !j["type"].is_string())
      throw TraceError(where + ": a trace event needs a string \"type\"");
    const std::string type = j["type"].get<std::string>();
    try {
      if (type == "header") {
        has_header = true;
        Json edges = Json::array();
        for (const Edge& e : g.graph.edges()) edges.push_back({e.u, e.v});
        const std::string mode = g.mode == AttackMode::node ? "node" : "edge";
        if (j.at("agents").get<int>() != g.graph.agents() || j.at("edges") != edges ||
            j.value("mode", std::string("edge")) != mode)
          throw TraceError(
              where + ": the trace was written for another graph or attack mode than " + s.path);
        run.scenario_sha1 = j.value("scenario_sha1", std::string());
        run.sha1_matches = run.scenario_sha1 == sha1_hex(s.text);
      } else if (type == "step") {
        if (!has_header) throw TraceError(where + ": a step record before the header");
        StepRow r = parse_step(j, g, where);
        if (r.k != static_cast<Step>(run.steps.size()))
          throw TraceError(
              fmt::format("{}: step {} where step {} was expected", where, r.k, run.steps.size()));
        run.steps.push_back(r);
      } else if (type == "summary") {
        run.has_summary = true;
        run.complete = j.value("complete", false);
        run.window = j.value("window", Step{0});
        if (j.contains("clusters")) run.summary_clusters = j.at("clusters").get<int>();
        if (j.contains("state_groups")) run.state_groups = j.at("state_groups").get<int>();
        if (j.contains("state_group_members")) run.state_group_members = j["state_group_members"];
        if (j.contains("x_final")) run.x_final = j["x_final"];
      } else if (type == "error") {
        run.errors.push_back(j.value("message", std::string()));
      }
    } catch (const Json::exception& e) {
      throw TraceError(where + ": " + type + " record: " + e.what());
    }
  }
  if (!has_header) throw TraceError(path + ": no header record (is this a jamsim trace?)");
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
