// `jamsim trace`: filters a trace by type, player and step range, or summarises it.
#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "app/cli/commands.hpp"

namespace jamsim {
namespace {

using Json = nlohmann::json;

// The player an event belongs to, if any: decisions name it; jams are the attacker's and
// recoveries the defender's.
std::optional<std::string> player_of(const Json& j) {
  const std::string type = j.value("type", "");
  if (j.contains("player") && j["player"].is_string()) return j["player"].get<std::string>();
  if (type == "jam") return "attacker";
  if (type == "recover") return "defender";
  return std::nullopt;
}

}  // namespace

int trace_command(const TraceCommand& cmd, std::ostream& out, std::ostream& err) {
  std::ifstream in(cmd.file);
  if (!in) {
    err << cmd.file << ": cannot read file\n";
    return kExitBadInput;
  }
  std::string line;
  int number = 0;
  std::map<std::string, int> decisions;
  std::map<std::string, std::uint64_t> nodes;
  Json last_step;
  Json summary;
  Json header;
  std::vector<std::string> errors;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    Json j;
    try {
      j = Json::parse(line);
    } catch (const Json::parse_error& e) {
      err << fmt::format("{}:{}: not a JSON object: {}\n", cmd.file, number, e.what());
      return kExitBadInput;
    }
    if (!j.is_object() || !j.contains("type") || !j["type"].is_string()) {
      err << fmt::format("{}:{}: a trace event needs a string \"type\"\n", cmd.file, number);
      return kExitBadInput;
    }
    const std::string type = j["type"].get<std::string>();
    if (cmd.summary) {
      if (type == "header") header = j;
      if (type == "decision") {
        const std::string who = j.value("player", "?");
        ++decisions[who];
        nodes[who] += j.value("nodes", std::uint64_t{0});
      }
      if (type == "step") last_step = j;
      if (type == "summary") summary = j;
      if (type == "error") errors.push_back(j.value("message", ""));
      continue;
    }
    if (!cmd.types.empty() &&
        std::find(cmd.types.begin(), cmd.types.end(), type) == cmd.types.end())
      continue;
    if (cmd.player) {
      const auto who = player_of(j);
      if (!who || *who != *cmd.player) continue;
    }
    if ((cmd.from || cmd.to) && j.contains("k") && j["k"].is_number_integer()) {
      const auto k = j["k"].get<Step>();
      if ((cmd.from && k < *cmd.from) || (cmd.to && k > *cmd.to)) continue;
    }
    out << line << "\n";
  }
  if (!cmd.summary) return kExitOk;

  if (!header.is_null())
    out << fmt::format("scenario: {} (jamsim {}, sha1 {})\n", header.value("scenario", "?"),
                       header.value("jamsim", "?"), header.value("scenario_sha1", "?"));
  for (const std::string who : {"attacker", "defender"}) {
    const std::string spent_key = who == "attacker" ? "spent_A" : "spent_D";
    const double spent = last_step.is_null() ? 0.0 : last_step.value(spent_key, 0.0);
    out << fmt::format("{}: {} decisions, {} tree nodes, spent {:g}", who, decisions[who],
                       nodes[who], spent);
    if (who == "defender" && !last_step.is_null())
      out << fmt::format(", wasted {:g}", last_step.value("wasted_D", 0.0));
    out << "\n";
  }
  if (!last_step.is_null())
    out << fmt::format("steps recorded: {}\n", last_step.value("k", Step{-1}) + 1);
  if (!summary.is_null()) {
    out << fmt::format("clusters: {}  state groups: {}\n", summary.value("clusters", 0),
                       summary.value("state_groups", 0));
    out << "cluster members: " << summary["cluster_members"].dump() << "\n";
    out << "final states: " << summary["x_final"].dump() << "\n";
  } else {
    out << "no summary event: the run did not finish\n";
  }
  for (const std::string& e : errors) out << "error: " << e << "\n";
  return kExitOk;
}

}  // namespace jamsim
