// `jamsim trace`: filters a trace by type, player and step range, or summarises it.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/commands.hpp"
#include "app/trace/trace_record.hpp"

namespace jamsim {
namespace {

// The player an event belongs to, if any: decisions name it; jams are the attacker's and
// recoveries the defender's.
std::optional<std::string> player_of(const TraceRecord& r) {
  if (r.has("player")) return r.string_or("player", "");
  if (r.type() == "jam") return "attacker";
  if (r.type() == "recover") return "defender";
  return std::nullopt;
}

bool selected(const TraceCommand& cmd, const TraceRecord& r) {
  if (!cmd.types.empty() &&
      std::find(cmd.types.begin(), cmd.types.end(), r.type()) == cmd.types.end())
    return false;
  if (cmd.player) {
    const auto who = player_of(r);
    if (!who || *who != *cmd.player) return false;
  }
  if ((cmd.from || cmd.to) && r.has("k")) {
    const Step k = r.integer("k");
    if ((cmd.from && k < *cmd.from) || (cmd.to && k > *cmd.to)) return false;
  }
  return true;
}

// What --summary prints, gathered as the records go by (no record is kept whole).
struct Gathered {
  std::optional<std::string> header;
  std::map<std::string, int> decisions;
  std::map<std::string, std::uint64_t> nodes;
  std::optional<Step> last_k;
  std::array<double, 2> spent{};
  double wasted = 0.0;
  std::optional<std::string> summary;
  std::vector<std::string> errors;

  void add(const TraceRecord& r) {
    const std::string& type = r.type();
    if (type == "header")
      header = fmt::format("scenario: {} (jamsim {}, sha1 {})\n", r.string_or("scenario", "?"),
                           r.string_or("jamsim", "?"), r.string_or("scenario_sha1", "?"));
    if (type == "decision") {
      const std::string who = r.string_or("player", "?");
      ++decisions[who];
      nodes[who] += r.count_or("nodes", 0);
    }
    if (type == "step") {
      last_k = r.integer_or("k", -1);
      spent = {r.number_or("spent_A", 0.0), r.number_or("spent_D", 0.0)};
      wasted = r.number_or("wasted_D", 0.0);
    }
    if (type == "summary") {
      const auto list = [&](const std::string& f) { return r.has(f) ? r.at(f).dump() : "null"; };
      summary = fmt::format("clusters: {}  state groups: {}\n", r.integer_or("clusters", 0),
                            r.integer_or("state_groups", 0)) +
                "cluster members: " + list("cluster_members") + "\n" +
                "final states: " + list("x_final") + "\n";
    }
    if (type == "error") errors.push_back(r.string_or("message", ""));
  }

  void print(std::ostream& out) {
    if (header) out << *header;
    for (const std::string who : {"attacker", "defender"}) {
      const double s = last_k ? spent[who == "attacker" ? 0 : 1] : 0.0;
      out << fmt::format("{}: {} decisions, {} tree nodes, spent {:g}", who, decisions[who],
                         nodes[who], s);
      if (who == "defender" && last_k) out << fmt::format(", wasted {:g}", wasted);
      out << "\n";
    }
    if (last_k) out << fmt::format("steps recorded: {}\n", *last_k + 1);
    out << (summary ? *summary : "no summary event: the run did not finish\n");
    for (const std::string& e : errors) out << "error: " << e << "\n";
  }
};

}  // namespace

int trace_command(const TraceCommand& cmd, std::ostream& out, std::ostream& err) {
  Gathered gathered;
  try {
    TraceReader reader(cmd.file);
    while (const auto r = reader.next()) {
      if (cmd.summary)
        gathered.add(*r);
      else if (selected(cmd, *r))
        out << r->text() << "\n";
    }
    for (const std::string& w : reader.warnings()) err << w << "\n";
  } catch (const TraceInputError& e) {
    err << e.what() << "\n";
    return exit_status(e);
  }
  if (cmd.summary) gathered.print(out);
  return kExitOk;
}

}  // namespace jamsim
