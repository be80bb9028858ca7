#include "app/cosim/external_swarm.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "players/codec/json_codec.hpp"
#include "players/strategies/external_strategy.hpp"

namespace jamsim {
namespace {

using Json = nlohmann::ordered_json;

[[noreturn]] void fail(const std::string& peer, const std::string& path,
                       const std::string& message) {
  throw PeerError(peer + ": " + path + ": " + message, false);
}

std::string kind_of(const Json& j) {
  if (j.is_array()) return "a list";
  if (j.is_object()) return "an object";
  if (j.is_string()) return "a string";
  if (j.is_null()) return "null";
  if (j.is_boolean()) return "a boolean";
  return "the number " + printable(j.dump(), 40);
}

double finite_number(const Json& j, const std::string& peer, const std::string& path) {
  if (!j.is_number()) fail(peer, path, "expected a number, got " + kind_of(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(peer, path, "must be a finite number");
  return v;
}

}  // namespace

std::string swarm_step_message(Step k, const EdgeSet& active, const State& x) {
  Json j;
  j["type"] = "step";
  j["k"] = k;
  j["active"] = codec::set_json(active);
  j["x"] = codec::state_json(x);
  return j.dump();
}

State parse_state_reply(const std::string& line, Step k, Eigen::Index rows, Eigen::Index cols,
                        const std::string& peer) {
  Json j;
  try {
    j = Json::parse(line);
  } catch (const Json::exception& e) {
    throw PeerError(peer + ": state: malformed JSON (" + printable(e.what(), 120) +
                        ") in the line \"" + printable(line, 80) + "\"",
                    false);
  }
  if (!j.is_object()) fail(peer, "state", "expected a JSON object, got " + kind_of(j));
  const auto type = j.find("type");
  if (type != j.end() && *type == "error") {
    const auto msg = j.find("message");
    throw PeerError(
        peer + ": reported an error instead of a state: " +
            (msg != j.end() && msg->is_string() ? printable(msg->get<std::string>(), 300)
                                                : std::string("(no message)")),
        false);
  }
  if (type == j.end() || *type != "state")
    fail(peer, "state.type", "expected \"state\" (the reply to step)");
  for (const auto& item : j.items())
    if (item.key() != "type" && item.key() != "k" && item.key() != "x")
      fail(peer, "state." + printable(item.key(), 40), "unknown key (expected one of: type, k, x)");
  const auto kk = j.find("k");
  if (kk == j.end()) fail(peer, "state.k", "required key is missing");
  if (!kk->is_number_integer() || kk->get<std::int64_t>() != k)
    fail(peer, "state.k", "expected " + std::to_string(k) + " (the step), got " + kind_of(*kk));
  const auto xs = j.find("x");
  if (xs == j.end()) fail(peer, "state.x", "required key is missing");
  if (!xs->is_array())
    fail(peer, "state.x",
         "expected a list of " + std::to_string(rows) + " rows, got " + kind_of(*xs));
  if (static_cast<Eigen::Index>(xs->size()) != rows)
    fail(peer, "state.x",
         "expected " + std::to_string(rows) + " rows (one per agent), got " +
             std::to_string(xs->size()));
  State x(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const Json& row = (*xs)[static_cast<std::size_t>(i)];
    const std::string path = "state.x[" + std::to_string(i) + "]";
    if (cols == 1 && row.is_number()) {
      x(i, 0) = finite_number(row, peer, path);
      continue;
    }
    if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != cols)
      fail(peer, path,
           "expected " + std::string(cols == 1 ? "a number or " : "") + "a list of " +
               std::to_string(cols) + " numbers (the state dimension), got " +
               (row.is_array() ? "a list of " + std::to_string(row.size()) : kind_of(row)));
    for (Eigen::Index c = 0; c < cols; ++c)
      x(i, c) = finite_number(row[static_cast<std::size_t>(c)], peer,
                              path + "[" + std::to_string(c) + "]");
  }
  return x;
}

void ExternalSwarmProcess::attach(Kernel& kernel) {
  id_ = kernel.add(*this);
  kernel.subscribe<LinksSettled>(id_);
}

void ExternalSwarmProcess::handle(const Event& event, Kernel& kernel) {
  const auto* settled = event.as<LinksSettled>();
  if (settled == nullptr) return;
  const std::string peer = peer_label(channel_.role());
  if (!channel_.open()) throw PeerError(channel_.closed_reason(), true);
  const auto deadline = deadline_after(reply_timeout_);
  channel_.send_line(swarm_step_message(settled->k, settled->active, x_), deadline);
  std::string line;
  try {
    line = channel_.receive_line(deadline);
  } catch (const PeerError& e) {
    throw PeerError(
        std::string(e.what()) + " (waiting for X[" + std::to_string(settled->k + 1) + "])",
        e.fatal());
  }
  x_ = parse_state_reply(line, settled->k, x_.rows(), x_.cols(), peer);
  kernel.publish(id_, settled->k, Phase::settle,
                 SwarmUpdated{settled->k, x_, disagreement(x_), graph_.group_index(settled->active),
                              graph_.component_count(settled->active)});
}

}  // namespace jamsim
