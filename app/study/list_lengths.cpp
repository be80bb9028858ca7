#include "app/study/list_lengths.hpp"

#include <yaml-cpp/yaml.h>
#include <optional>

#include "app/errors/input_error.hpp"
#include "app/scenario/yaml_reader.hpp"

namespace jamsim::study {
namespace {

// The node at the dotted `path` below `node` (path "" is the node itself), or nothing.
std::optional<YAML::Node> at(const YAML::Node& root, const std::string& path) {
  // reset, never `=`: assigning one yaml-cpp node to another rewrites the first one's tree.
  YAML::Node node;
  node.reset(root);
  std::size_t begin = 0;
  while (begin < path.size()) {
    const std::size_t dot = std::min(path.find('.', begin), path.size());
    if (!node.IsMap()) return std::nullopt;
    const YAML::Node& here = node;  // const: operator[] would add the key
    const YAML::Node child = here[path.substr(begin, dot - begin)];
    if (!child.IsDefined()) return std::nullopt;
    node.reset(child);
    begin = dot + 1;
  }
  return node;
}

// The base value of `key`: the last `set` entry that is the key or holds it, else the file's.
std::optional<YAML::Node> base_value(const Study& study, const std::optional<YAML::Node>& file,
                                     const std::string& key) {
  for (auto s = study.set.rbegin(); s != study.set.rend(); ++s) {
    if (key == s->key) return YAML::Load(s->value.canonical);
    if (key.rfind(s->key + ".", 0) == 0)
      return at(YAML::Load(s->value.canonical), key.substr(s->key.size() + 1));
  }
  return file ? at(*file, key) : std::nullopt;
}

}  // namespace

ListLengths list_lengths(const Study& study, const std::string& scenario_text) {
  std::optional<YAML::Node> file;
  try {
    // The reader's guards (size, one document, no parser loop) before anything is built.
    if (const auto root = yaml::Reader(study.scenario).document(scenario_text, "a scenario file"))
      file = root->node;
  } catch (const InputError&) {
    // The runs' loads report it.
  }
  ListLengths out;
  for (const RandomKey& k : study.random) {
    if (k.kind == Distribution::choice) continue;
    const std::optional<YAML::Node> v = base_value(study, file, k.key);
    if (v && v->IsSequence()) out[k.key] = v->size();
  }
  return out;
}

}  // namespace jamsim::study
