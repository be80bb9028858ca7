// Generated radio graphs (a scenario's network.generate, docs/scenario.md "Generated networks"):
// pure functions of their parameters and seed, the same on every platform. Nodes are numbered
// 0..n-1 in the order they are made; edges come out in lexicographic order (u, v) with u < v.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "agents/consensus.hpp"
#include "agents/graph.hpp"

namespace jamsim {

enum class NetworkKind { geometric, erdos_renyi, grid, ring, path, star, complete };
// What happens when a graph comes out disconnected: draw again with the next seed, keep its
// largest component, or refuse.
enum class ConnectRule { resample, largest, error };

const char* to_string(NetworkKind kind);
const char* to_string(ConnectRule rule);
bool is_random(NetworkKind kind);

// The bounds that keep a generation's memory and time bounded whatever its input.
inline constexpr int kMaxGeneratedAgents = 100000;  // every kind
inline constexpr int kMaxRandomAgents = 5000;       // geometric and erdos-renyi test all pairs
inline constexpr std::int64_t kMaxGeneratedEdges = 1000000;
inline constexpr int kMaxResampleTries = 1000;
inline constexpr std::int64_t kMaxPairTests = 1000000000;  // over all of resample's tries

struct GenerateSpec {
  NetworkKind kind = NetworkKind::path;
  int agents = 0;          // every kind but grid
  int rows = 0;            // grid
  int cols = 0;            // grid
  int dim = 2;             // geometric: 2 or 3
  double radius = 0;       // geometric
  double p = 0;            // erdos-renyi
  std::uint64_t seed = 0;  // the random kinds
  ConnectRule connect = ConnectRule::resample;
};

struct GeneratedNetwork {
  int agents = 0;
  std::vector<Edge> edges;  // lexicographic (u, v), u < v
  State positions;          // geometric: n x dim, in the unit square (cube); else 0 x 0
  std::uint64_t seed = 0;   // the seed of the graph kept (resample: seed + tries - 1)
  int tries = 1;            // graphs drawn (resample: up to kMaxResampleTries)
  // For each agent, its index in the drawn graph (largest renumbers the kept component's agents
  // in increasing order of their drawn index); the identity otherwise.
  std::vector<int> drawn_index;
};

// A generation that cannot be done; `key` is the generate key it is about ("agents", "connect",
// ...), for the loader to locate.
class GenerateError : public std::invalid_argument {
 public:
  GenerateError(std::string key, const std::string& what)
      : std::invalid_argument(what), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// Throws GenerateError when the parameters are out of range, a bound above would be passed
// (checked before anything is allocated where it can be), or the connect rule refuses.
GeneratedNetwork generate_network(const GenerateSpec& spec);

// How many graphs connect: resample draws at most for `agents`: kMaxResampleTries, or fewer so
// that all of them test at most kMaxPairTests pairs (at least one).
int resample_tries(int agents);

// One draw of a random kind, or the deterministic kinds, before any connect rule (exposed for
// tests). Throws GenerateError past kMaxGeneratedEdges.
GeneratedNetwork draw_network(const GenerateSpec& spec, std::uint64_t seed);

}  // namespace jamsim
