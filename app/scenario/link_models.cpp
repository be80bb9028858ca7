#include "app/scenario/link_models.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <stdexcept>
#include <utility>

#include "agents/generate/geometry_gains.hpp"

namespace jamsim {
namespace {

LinkModel parse_binary(const LinkModelInput& in) {
  return LinkModel::binary(in.edges);
}

// path_loss and jammer: the gains from the agents' positions (agents/generate/geometry_gains.hpp),
// instead of explicit gains and jam_gains.
void read_geometry(const LinkModelInput& in, SinrParams& p) {
  const yaml::Reader& r = in.reader;
  const auto loss = in.fields.get("path_loss");
  const auto jammer = in.fields.get("jammer");
  if (!loss && !jammer) return;
  for (const char* key : {"gains", "jam_gains"})
    if (const auto x = in.fields.get(key))
      r.fail(x->key_mark, x->path,
             "path_loss takes the gains from the agents' positions: give either path_loss and "
             "jammer, or gains and jam_gains");
  if (!loss) r.missing(in.section, "path_loss", "the jammer's gains come from its distance");
  if (!jammer) r.missing(in.section, "jammer", "path_loss takes the jammer's gains from it");
  if (in.positions == nullptr)
    r.fail(loss->key_mark, loss->path,
           "path_loss takes the gains from the agents' positions, and this network has none "
           "(network.generate with kind geometric gives them)");
  const double alpha = r.positive(*loss);
  const std::vector<yaml::Val> items = r.items(*jammer);
  if (static_cast<Eigen::Index>(items.size()) != in.positions->cols())
    r.fail(*jammer, "expected the jammer's position as " + std::to_string(in.positions->cols()) +
                        " numbers (the agents' dimension), got " + std::to_string(items.size()));
  std::vector<double> where;
  for (const yaml::Val& item : items) where.push_back(r.number(item));
  try {
    GeometryGains g = geometry_gains(*in.positions, in.edge_list, alpha, where);
    p.gains = std::move(g.gains);
    p.jam_gains = std::move(g.jam_gains);
  } catch (const std::invalid_argument& e) {
    r.fail(*loss, e.what());
  }
}

LinkModel parse_sinr(const LinkModelInput& in) {
  const yaml::Reader& r = in.reader;
  SinrParams p;
  auto read = [&](const char* key, double& into, bool may_be_zero) {
    if (const auto x = in.fields.get(key)) into = may_be_zero ? r.non_negative(*x) : r.positive(*x);
  };
  read("noise", p.noise, false);
  read("tx_power", p.tx_power, false);
  read("boost_power", p.boost_power, false);
  read("jam_normal", p.jam_normal, true);
  read("jam_strong", p.jam_strong, true);
  read("threshold", p.threshold, false);
  auto per_edge = [&](const char* key, std::vector<double>& into) {
    const auto x = in.fields.get(key);
    if (!x) return;
    const std::vector<yaml::Val> items = r.items(*x);
    if (items.size() != static_cast<std::size_t>(in.edges))
      r.fail(*x, "expected one gain per edge: got " + std::to_string(items.size()) + " for " +
                     std::to_string(in.edges) + " edges");
    for (const yaml::Val& item : items) into.push_back(r.positive(item));
  };
  read_geometry(in, p);  // first: it refuses gains and jam_gains beside path_loss
  per_edge("gains", p.gains);
  per_edge("jam_gains", p.jam_gains);
  LinkModel link = LinkModel::binary(0);
  try {
    link = LinkModel::sinr(p, in.edges);
  } catch (const std::invalid_argument& e) {
    r.fail(in.section, e.what());
  }
  const EdgeSet quiet_down = link.down_when_quiet();
  if (quiet_down.any()) {
    const int e = quiet_down.to_list().front();
    r.fail(in.section, in.edge_label(e) + " is down with no jamming and no boost: SINR " +
                           yaml::format_number(link.sinr_of(e, JamLevel::none, false)) +
                           " < threshold " + yaml::format_number(p.threshold));
  }
  return link;
}

LinkModels built_in() {
  LinkModels models;
  models.add({"binary", {}, parse_binary});
  models.add({"sinr",
              {"noise", "tx_power", "boost_power", "jam_normal", "jam_strong", "threshold", "gains",
               "jam_gains", "path_loss", "jammer"},
              parse_sinr});
  return models;
}

// yaml::Reader::fields takes its keys as a literal list; this passes a runtime list of up to
// kMaxKeys keys through one instantiation per length.
constexpr std::size_t kMaxKeys = 32;
using Keys = std::vector<const char*>;
using FieldsOf = yaml::Fields (*)(const yaml::Reader&, const yaml::Val&, const Keys&);

template <std::size_t... I>
yaml::Fields fields_of(const yaml::Reader& r, const yaml::Val& v, const Keys& keys,
                       std::index_sequence<I...>) {
  return r.fields(v, {keys[I]...});
}

template <std::size_t... N>
constexpr std::array<FieldsOf, sizeof...(N)> fields_table(std::index_sequence<N...>) {
  return {[](const yaml::Reader& r, const yaml::Val& v, const Keys& keys) {
    return fields_of(r, v, keys, std::make_index_sequence<N>{});
  }...};
}

}  // namespace

bool LinkModelEntry::takes(std::string_view key) const {
  for (const std::string& k : keys)
    if (k == key) return true;
  return false;
}

const LinkModelEntry& LinkModels::add(LinkModelEntry entry) {
  if (entry.name.empty()) throw std::invalid_argument("a link model needs a name");
  if (find(entry.name) != nullptr)
    throw std::invalid_argument("link model " + entry.name + " is registered already");
  return entries_.emplace_back(std::move(entry));
}

const LinkModelEntry* LinkModels::find(std::string_view name) const {
  for (const LinkModelEntry& e : entries_)
    if (e.name == name) return &e;
  return nullptr;
}

std::vector<std::string> LinkModels::names() const {
  std::vector<std::string> out;
  for (const LinkModelEntry& e : entries_) out.push_back(e.name);
  return out;
}

std::vector<std::string> LinkModels::section_keys() const {
  std::vector<std::string> out{"model"};
  for (const LinkModelEntry& e : entries_)
    for (const std::string& k : e.keys)
      if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
  return out;
}

std::string LinkModels::takers(std::string_view key) const {
  std::string out;
  for (const LinkModelEntry& e : entries_)
    if (e.takes(key)) out += (out.empty() ? "" : " or ") + e.name;
  return out;
}

LinkModels& link_models() {
  static LinkModels registry = built_in();
  return registry;
}

yaml::Fields link_fields(const yaml::Reader& r, const yaml::Val& v) {
  static constexpr auto table = fields_table(std::make_index_sequence<kMaxKeys + 1>{});
  const std::vector<std::string> names = link_models().section_keys();
  if (names.size() > kMaxKeys)
    throw std::logic_error("the link models take more than 32 keys together");
  Keys keys;
  for (const std::string& k : names) keys.push_back(k.c_str());
  return table[keys.size()](r, v, keys);
}

}  // namespace jamsim
