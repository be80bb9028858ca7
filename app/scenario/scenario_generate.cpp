// network.generate (a graph made from a few parameters instead of listed agents and edges),
// network.weights given as a rule (metropolis, max-degree) and network.x0 drawn uniformly
// (docs/scenario.md, "Generated networks"). The generators are the model's
// (agents/generate/); this file reads their keys and locates their refusals.
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "agents/generate/generate_network.hpp"
#include "agents/generate/network_weights.hpp"
#include "agents/generate/uniform_states.hpp"
#include "app/scenario/scenario_parser.hpp"

namespace jamsim::scenario_detail {
namespace {

constexpr std::array kKinds{NetworkKind::geometric, NetworkKind::erdos_renyi, NetworkKind::grid,
                            NetworkKind::ring,      NetworkKind::path,        NetworkKind::star,
                            NetworkKind::complete};

std::vector<std::string> kind_names() {
  std::vector<std::string> out;
  for (const NetworkKind k : kKinds) out.emplace_back(to_string(k));
  return out;
}

NetworkKind kind_named(const std::string& name) {
  for (const NetworkKind k : kKinds)
    if (name == to_string(k)) return k;
  return NetworkKind::complete;  // not reached: the name was one of kind_names()
}

// The kinds that take a key, joined by " or " (every key but `kind` belongs to some).
std::string takers(const std::string& key) {
  if (key == "agents") return "every kind but grid";
  if (key == "rows" || key == "cols") return "kind grid";
  if (key == "dim" || key == "radius") return "kind geometric";
  if (key == "p") return "kind erdos-renyi";
  return "kind geometric or erdos-renyi";  // seed, connect
}

bool takes(NetworkKind kind, const std::string& key) {
  if (key == "kind") return true;
  if (key == "agents") return kind != NetworkKind::grid;
  if (key == "rows" || key == "cols") return kind == NetworkKind::grid;
  if (key == "dim" || key == "radius") return kind == NetworkKind::geometric;
  if (key == "p") return kind == NetworkKind::erdos_renyi;
  return is_random(kind);  // seed, connect
}

}  // namespace

void ScenarioParser::parse_generate(const Val& v) {
  const Fields gf =
      r_.fields(v, {"kind", "agents", "rows", "cols", "dim", "radius", "p", "seed", "connect"});
  const std::string kind = r_.word(gf.require("kind"), kind_names());
  GenerateSpec spec;
  spec.kind = kind_named(kind);
  for (std::size_t i = 0; i < gf.names().size(); ++i)
    if (!takes(spec.kind, gf.names()[i]))
      r_.fail(gf.entries()[i].key_mark, gf.entries()[i].path,
              "only " + takers(gf.names()[i]) + " takes this key (this one is " + kind + ")");
  read_generate_sizes(gf, spec);
  try {
    GeneratedNetwork g = generate_network(spec);
    agents_ = g.agents;
    edges_ = std::move(g.edges);
    out_.generated =
        GeneratedNetworkInfo{kind,
                             is_random(spec.kind) ? to_string(spec.connect) : "",
                             g.seed,
                             g.tries,
                             spec.kind == NetworkKind::grid ? spec.rows * spec.cols : spec.agents,
                             std::move(g.positions)};
  } catch (const GenerateError& e) {
    const auto at = gf.get(e.key());
    r_.fail(at ? *at : v, e.what());
  }
}

void ScenarioParser::read_generate_sizes(const Fields& gf, GenerateSpec& spec) const {
  const bool random = is_random(spec.kind);
  if (spec.kind == NetworkKind::grid) {
    spec.rows = static_cast<int>(r_.in_range(gf.require("rows"), 1, kMaxGeneratedAgents));
    spec.cols = static_cast<int>(r_.in_range(gf.require("cols"), 1, kMaxGeneratedAgents));
  } else {
    spec.agents =
        static_cast<int>(r_.in_range(gf.require("agents"), spec.kind == NetworkKind::ring ? 3 : 2,
                                     random ? kMaxRandomAgents : kMaxGeneratedAgents));
  }
  if (spec.kind == NetworkKind::geometric) {
    spec.radius = r_.positive(gf.require("radius"));
    if (const auto d = gf.get("dim")) spec.dim = static_cast<int>(r_.in_range(*d, 2, 3));
  }
  if (spec.kind == NetworkKind::erdos_renyi) {
    const Val p = gf.require("p");
    spec.p = r_.positive(p);
    if (spec.p > 1) r_.fail(p, "p is a probability: at most 1, got " + format_number(spec.p));
  }
  if (!random) return;
  spec.seed =
      static_cast<std::uint64_t>(r_.at_least(gf.require("seed", "the graph is drawn from it"), 0));
  if (const auto c = gf.get("connect")) {
    const std::string rule = r_.word(*c, {"resample", "largest", "error"});
    spec.connect = rule == "largest" ? ConnectRule::largest
                   : rule == "error" ? ConnectRule::error
                                     : ConnectRule::resample;
  }
}

// A listed network's agent count is bounded by its x0 list, read after the weights; computed
// weights and drawn states have no list, so they take the generator's bound instead.
void ScenarioParser::check_drawn_size(const Val& v, const std::string& what) const {
  if (n() > kMaxGeneratedAgents)
    r_.fail(v, what + " takes at most " + std::to_string(kMaxGeneratedAgents) +
                   " agents; this network has " + std::to_string(n()));
}

// A rule's weights, from the graph's degrees: metropolis or max-degree.
std::vector<double> ScenarioParser::rule_weights(const Val& v) const {
  check_drawn_size(v, "weights by rule");
  if (r_.word(v, {"metropolis", "max-degree"}) == "metropolis")
    return metropolis_weights(n(), edges_);
  return max_degree_weights(n(), edges_);
}

// x0: {uniform: [lo, hi], seed: s, dim: d}: agent by agent, coordinate by coordinate.
void ScenarioParser::parse_x0_uniform(const Val& v) {
  const Fields xf = r_.fields(v, {"uniform", "seed", "dim"});
  const Val range = xf.require("uniform");
  const std::vector<Val> ends = r_.items(range);
  if (ends.size() != 2)
    r_.fail(range, "expected [lo, hi], got " + std::to_string(ends.size()) + " numbers");
  const double lo = r_.number(ends[0]);
  const double hi = r_.number(ends[1]);
  if (!(lo < hi))
    r_.fail(range, "expected lo < hi, got [" + format_number(lo) + ", " + format_number(hi) + "]");
  if (!std::isfinite(hi - lo)) r_.fail(range, "hi - lo overflows a double");
  const auto seed = static_cast<std::uint64_t>(
      r_.at_least(xf.require("seed", "the states are drawn from it"), 0));
  int dim = 1;
  if (const auto d = xf.get("dim")) dim = static_cast<int>(r_.in_range(*d, 1, kMaxDrawnDim));
  check_drawn_size(v, "a drawn x0");
  out_.x0 = uniform_states(n(), dim, lo, hi, seed);
}

}  // namespace jamsim::scenario_detail
