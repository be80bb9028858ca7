// The JSON document of `jamsim analyze --json`. Keys keep the documented order (docs/analysis.md).
#include "agents/connectivity.hpp"
#include "app/analyze/report.hpp"
#include "app/text/text.hpp"

namespace jamsim::analysis {
namespace {

Json graph_json(const Analysis& a) {
  Json j;
  const GraphFacts& facts = a.context.facts;
  j["scenario"] = a.scenario.name;
  j["scenario_path"] = escape_invalid_utf8(a.scenario.path);
  j["mode"] = to_string(a.context.g.mode);
  j["agents"] = facts.n;
  j["edges"] = facts.m;
  j["edge_connectivity"] = facts.lambda;
  j["node_connectivity"] = facts.kappa;
  j["theta"] = facts.theta ? Json(*facts.theta) : Json(nullptr);
  j["theta_nodes"] = facts.theta_nodes ? Json(*facts.theta_nodes) : Json(nullptr);
  j["limits"] = {{"theta_max_agents", kMaxThetaAgents},
                 {"theta_nodes_max_agents", kMaxThetaNodesAgents}};
  return j;
}

Json player_json(const PlayerFacts& p) {
  Json q;
  q["strategy"] = p.strategy;
  q["horizon"] = p.horizon;
  q["period"] = p.periodic ? Json(p.period) : Json(nullptr);
  q["offset"] = p.periodic ? Json(p.offset) : Json(nullptr);
  q["kappa"] = p.kappa;
  q["rho"] = p.rho;
  return q;
}

Json parameters_json(const Context& c) {
  const GameSpec& g = c.g;
  Json params;
  params["a"] = g.a;
  params["b"] = g.b;
  params["link"] = to_string(g.link.kind());
  params["paper_link_semantics"] = c.paper_link;
  params["attacker"] = player_json(c.att);
  params["defender"] = player_json(c.def);
  params["attacker"]["cost_normal"] = g.cost_normal;
  params["attacker"]["cost_strong"] = g.cost_strong;
  params["defender"]["cost_recover"] = g.cost_recover;
  return params;
}

Json conditions_json(const Conditions& cond) {
  Json conds;
  conds["a"] = {{"b_zero", cond.b_zero},
                {"horizon_ok", cond.horizon_ok},
                {"lcm", cond.periodic ? Json(cond.lcm) : Json(nullptr)},
                {"lcm_is_attacker_period", cond.lcm_ok},
                {"offsets_aligned", cond.periodic ? Json(cond.offsets_ok) : Json(nullptr)},
                {"holds", cond.a},
                {"text", cond.a_text}};
  conds["b"] = {{"b_zero", cond.b_zero},
                {"defender_period_one", cond.td_one},
                {"holds", cond.b},
                {"text", cond.b_text}};
  conds["a_or_b"] = cond.any();
  return conds;
}

Json prediction_json(const Forecast& f) {
  Json p;
  switch (f.prediction) {
    case Prediction::none:
      p["kind"] = "none";
      break;
    case Prediction::consensus:
      p["kind"] = "consensus";
      p["clusters_at_most"] = 1;
      break;
    case Prediction::at_most:
      p["kind"] = "clusters_at_most";
      p["clusters_at_most"] = f.bound;
      if (f.counted_bound) p["clusters_at_most_counting_attacked"] = *f.counted_bound;
      break;
    case Prediction::all_apart:
      p["kind"] = "all_apart";
      p["clusters"] = f.bound;
      break;
  }
  return p;
}

Json implication_json(const Implication& im, const Verdict* verdict) {
  const CatalogueEntry& e = *im.entry;
  Json j;
  j["id"] = e.id;
  j["label"] = *e.label == '\0' ? Json(nullptr) : Json(e.label);
  j["source"] = e.source;
  j["proven"] = e.proven;
  j["statement"] = e.statement;
  j["applies"] = im.applies();
  j["why_not"] = im.applies() ? Json(nullptr) : Json(im.why_not);
  j["condition"] = im.condition;
  const std::optional<bool>& holds = im.forecast.condition_holds;
  j["condition_holds"] = holds ? Json(*holds) : Json(nullptr);
  j["implies"] = im.forecast.implies;
  j["here"] = im.forecast.here;
  j["prediction"] = prediction_json(im.forecast);
  if (verdict) {
    j["verdict"] = verdict->verdict;
    j["detail"] = verdict->detail;
  }
  return j;
}

Json checks_json(const std::vector<TraceCheck>& checks) {
  Json list = Json::array();
  for (const TraceCheck& c : checks)
    list.push_back({{"id", c.id},
                    {"source", c.source},
                    {"fact", c.fact},
                    {"passed", c.passed},
                    {"detail", c.passed ? Json(nullptr) : Json(c.detail)}});
  return list;
}

Json run_json(const Run& run) {
  Json r;
  r["file"] = run.file;
  r["scenario_matches"] = run.sha1_matches;
  r["steps"] = run.steps.size();
  r["complete"] = run.complete;
  r["errors"] = run.errors;
  r["window"] = run.window_length;
  r["clusters"] = run.cluster_count();
  r["cluster_members"] = run.clusters;
  r["consensus"] = run.consensus();
  r["state_groups"] = run.state_groups ? Json(*run.state_groups) : Json(nullptr);
  r["state_group_members"] = run.state_group_members;
  r["x_final"] = run.x_final;
  r["disconnected_steps"] = run.disconnected_steps;
  const StepRow* last = run.last();
  r["spent_A"] = last ? last->spent_a : 0.0;
  r["spent_D"] = last ? last->spent_d : 0.0;
  r["wasted_D"] = last ? last->wasted_d : 0.0;
  r["attacker_window_rate"] = run.spend_rate_a();
  r["attacker_reserve"] = run.reserve_a;
  r["checks"] = checks_json(run.checks);
  return r;
}

}  // namespace

void write_json_report(const Analysis& a, std::ostream& out) {
  const Context& c = a.context;
  Json j = graph_json(a);
  j["parameters"] = parameters_json(c);
  j["ratios"] = {{"per", to_string(c.g.mode)},
                 {"rho_over_beta", c.ratio},
                 {"rho_over_beta_strong", c.ratio_bar},
                 {"floor_rho_over_beta", floor_ratio(c.ratio)},
                 {"floor_rho_over_beta_strong", floor_ratio(c.ratio_bar)}};
  j["conditions"] = conditions_json(c.cond);
  Json list = Json::array();
  for (std::size_t i = 0; i < a.implications.size(); ++i)
    list.push_back(implication_json(a.implications[i], a.run ? &a.verdicts[i] : nullptr));
  j["implications"] = list;
  j["run"] = a.run ? run_json(*a.run) : Json(nullptr);
  j["inconsistent"] = a.inconsistent;
  out << j.dump(2) << "\n";
}

}  // namespace jamsim::analysis
