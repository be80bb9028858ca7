// The link models a scenario may name (network.link.model): one registry whose entries give the
// keys each model takes and the parser that builds it from them. The loader lists its names when
// a model is unknown and refuses a key the named model does not take. The built-in models,
// binary and sinr, are registered in link_models.cpp, one line each; a program or a test may add
// more before it loads a scenario (docs/architecture.md, "Adding a link model").
#pragma once

#include <deque>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "agents/consensus.hpp"
#include "agents/graph.hpp"
#include "agents/link_model.hpp"
#include "app/scenario/yaml_reader.hpp"

namespace jamsim {

// What a model's parser is given: the link section and its keys, already checked against the
// keys its entry lists, and the network it serves.
struct LinkModelInput {
  const yaml::Reader& reader;
  const yaml::Val& section;
  const yaml::Fields& fields;
  int edges;
  std::function<std::string(int edge)> edge_label;  // "edge 0 (a-b)", for messages
  const std::vector<Edge>& edge_list;
  const State* positions;  // the agents' positions (a generated geometric network), or null
};

struct LinkModelEntry {
  std::string name;               // as written in network.link.model
  std::vector<std::string> keys;  // the keys it takes besides `model`
  // Refuses a bad value through `reader` (an InputError naming the key and line).
  std::function<LinkModel(const LinkModelInput&)> parse;

  bool takes(std::string_view key) const;
};

class LinkModels {
 public:
  // Throws std::invalid_argument for an empty or already registered name. Register before any
  // scenario is loaded.
  const LinkModelEntry& add(LinkModelEntry entry);
  const LinkModelEntry* find(std::string_view name) const;
  // In the order of registration: the order the loader's "expected one of" message lists them.
  std::vector<std::string> names() const;
  // `model` and then every registered model's keys, each once: the link section's known keys.
  std::vector<std::string> section_keys() const;
  // The models that take a key, joined by " or " ("sinr").
  std::string takers(std::string_view key) const;

 private:
  std::deque<LinkModelEntry> entries_;  // a deque: adding never moves an entry (nor its name)
};

// The registry, with the built-in models: binary, sinr.
LinkModels& link_models();

// The link section's fields, checked against section_keys() (a runtime list, which
// yaml::Reader::fields, taking a literal list, cannot be given directly).
yaml::Fields link_fields(const yaml::Reader& r, const yaml::Val& v);

}  // namespace jamsim
