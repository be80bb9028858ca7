// The human report of `jamsim analyze`: the graph, the attacker's energy, conditions (a)/(b),
// each implication in full, the run, and a summary table.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <sstream>

#include "agents/connectivity.hpp"
#include "app/analyze/report.hpp"

namespace jamsim::analysis {
namespace {

std::string list_text(const std::optional<std::vector<int>>& v) {
  return v ? fmt::format("[{}]", fmt::join(*v, ", ")) : std::string("not computed");
}

// The first words of a reason, for a table cell (the full reason is in the block above it).
std::string shortened(const std::string& text, std::size_t width) {
  if (text.size() <= width) return text;
  const std::size_t cut = text.rfind(' ', width - 3);
  return text.substr(0, cut == std::string::npos ? width - 3 : cut) + "...";
}

// Numbers of a JSON value to 6 significant digits, for the report (the JSON keeps them all).
std::string numbers_text(const Json& j) {
  if (j.is_number()) return fmt::format("{:.6g}", j.get<double>());
  if (!j.is_array()) return j.dump();
  std::vector<std::string> parts;
  for (const Json& item : j) parts.push_back(numbers_text(item));
  return fmt::format("[{}]", fmt::join(parts, ", "));
}

std::vector<std::string> wrap(const std::string& text, std::size_t width) {
  std::vector<std::string> lines;
  std::istringstream words(text);
  std::string word;
  std::string line;
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

void print_wrapped(std::ostream& out, const std::string& indent, const std::string& text) {
  for (const std::string& l : wrap(text, 100 - indent.size())) out << indent << l << "\n";
}

void write_graph(const Analysis& a, std::ostream& out) {
  const GraphFacts& facts = a.context.facts;
  out << fmt::format("jamsim analyze: {} ({})\n\n", a.scenario.name, a.scenario.path);
  out << "Graph\n";
  out << fmt::format(
      "  n = {} agents, m = {} edges; edge connectivity lambda = {}, node "
      "connectivity = {}\n",
      facts.n, facts.m, facts.lambda, facts.kappa);
  out << fmt::format("  Theta   (i = 1..m) = {}   (Theta_0 = 1)\n", list_text(facts.theta));
  out << fmt::format("  Theta_V (i = 1..n) = {}\n", list_text(facts.theta_nodes));
  if (!facts.theta)
    out << fmt::format("  Theta is computed for n <= {} only (the enumeration grows as 3^n)\n",
                       kMaxThetaAgents);
  if (!facts.theta_nodes)
    out << fmt::format("  Theta_V is computed for n <= {} only (the enumeration grows as 2^n)\n",
                       kMaxThetaNodesAgents);
}

void write_energy_and_conditions(const Context& c, std::ostream& out) {
  const char* per = to_string(c.g.mode);
  out << fmt::format("\nAttacker energy ({} mode, costs per {})\n", per, per);
  out << fmt::format("  {}   (floor {})\n", ratio_text(c, false), floor_ratio(c.ratio));
  out << fmt::format("  {}   (floor {})\n", ratio_text(c, true), floor_ratio(c.ratio_bar));
  out << fmt::format("\nConditions (a) and (b) of Propositions lem3 and lem6 ({}; {})\n",
                     schedule_text(c.att, "A"), schedule_text(c.def, "D"));
  print_wrapped(out, "  ",
                fmt::format("(a) {} => {}", c.cond.a_text, c.cond.a ? "holds" : "does not hold"));
  print_wrapped(out, "  ",
                fmt::format("(b) {} => {}", c.cond.b_text, c.cond.b ? "holds" : "does not hold"));
  if (!c.paper_link)
    out << "  the link model does not behave like the paper's: results that rely on it do not "
           "apply\n";
}

void write_implication(const Implication& im, const Verdict* verdict, std::ostream& out) {
  const CatalogueEntry& e = *im.entry;
  out << fmt::format("\n  [{}] {}{}\n", e.id, e.source, e.proven ? "" : " (no proof given)");
  print_wrapped(out, "    ", e.statement);
  const std::optional<bool>& holds = im.forecast.condition_holds;
  const std::string evaluated = im.condition +
                                (holds ? (*holds ? ": holds" : ": fails") : std::string()) + "; " +
                                im.forecast.here;
  print_wrapped(out, "    ",
                im.applies() ? "Here: " + evaluated
                             : "Not applicable: " + im.why_not + ". (" + evaluated + ")");
  if (verdict)
    print_wrapped(out, "    ",
                  fmt::format("Run: {}{}. {}", verdict->loud ? "INCONSISTENT, " : "",
                              verdict->verdict, verdict->detail));
}

void write_implications(const Analysis& a, std::ostream& out) {
  out << "\nWhat the paper's results imply for this scenario\n";
  for (std::size_t i = 0; i < a.implications.size(); ++i) {
    const Implication& im = a.implications[i];
    // The other attack mode's results are listed in the table only.
    if (!im.applies() && im.entry->mode != a.context.g.mode) continue;
    write_implication(im, a.run ? &a.verdicts[i] : nullptr, out);
  }
}

void write_spending(const Run& run, const Context& c, std::ostream& out) {
  const StepRow* last = run.last();
  if (!last) return;
  out << fmt::format(
      "  attacker: spent {} (supply {}); last {} steps: {} per step, rho^A = "
      "{}; reserve {}\n",
      num(last->spent_a), num(last->supply_a), run.window_length, num(run.spend_rate_a()),
      num(c.att.rho), num(run.reserve_a));
  out << fmt::format("  defender: spent {} (supply {}), wasted {}\n", num(last->spent_d),
                     num(last->supply_d), num(last->wasted_d));
}

void write_checks(const Run& run, std::ostream& out) {
  int failed = 0;
  for (const TraceCheck& c : run.checks)
    if (!c.passed) {
      ++failed;
      out << fmt::format("  INCONSISTENT trace: {} ({}): {}\n", c.fact, c.source, c.detail);
    }
  if (failed == 0)
    out << fmt::format("  trace checks: all {} facts every run satisfies hold\n",
                       run.checks.size());
}

void write_run(const Run& run, const Context& c, std::ostream& out) {
  out << fmt::format("\nRun ({}): {} steps{}\n", run.file, run.steps.size(),
                     run.complete ? ", complete" : ", INCOMPLETE");
  if (!run.sha1_matches)
    out << "  warning: the scenario file has changed since this trace was written (sha1 "
           "differs)\n";
  for (const std::string& e : run.errors) out << "  error event: " << e << "\n";
  out << fmt::format("  clusters (union of the active graphs over the last {} steps): {} {}\n",
                     run.window_length, run.cluster_count(), group_text(run.clusters));
  out << fmt::format("  consensus: {}", run.consensus() ? "yes" : "no");
  if (run.state_groups) out << fmt::format("; state groups: {}", *run.state_groups);
  if (!run.x_final.is_null()) out << "; final states " << numbers_text(run.x_final);
  out << "\n";
  out << fmt::format("  graph disconnected at {} of {} steps\n", run.disconnected_steps,
                     run.steps.size());
  write_spending(run, c, out);
  write_checks(run, out);
}

void write_summary(const Analysis& a, std::ostream& out) {
  out << "\nSummary\n";
  std::size_t id_width = 6;
  std::size_t implies_width = 7;
  for (const Implication& im : a.implications) {
    id_width = std::max(id_width, std::char_traits<char>::length(im.entry->id));
    implies_width = std::max(implies_width, im.forecast.implies.size() + (im.applies() ? 0 : 2));
  }
  out << fmt::format("  {:<{}}  {:<11}  {:<5}  {:<{}}  {}\n", "result", id_width, "kind", "holds",
                     "implies", implies_width, a.run ? "run" : "applies");
  for (std::size_t i = 0; i < a.implications.size(); ++i) {
    const Implication& im = a.implications[i];
    const std::optional<bool>& holds = im.forecast.condition_holds;
    const std::string holds_text = holds ? (*holds ? "yes" : "no") : "-";
    std::string last =
        a.run ? a.verdicts[i].verdict : (im.applies() ? "yes" : "no: " + shortened(im.why_not, 60));
    if (a.run && a.verdicts[i].loud) last = "INCONSISTENT (proven result)";
    out << fmt::format("  {:<{}}  {:<11}  {:<5}  {:<{}}  {}\n", im.entry->id, id_width,
                       im.entry->proven ? "proposition" : "remark", holds_text,
                       im.applies() ? im.forecast.implies : "(" + im.forecast.implies + ")",
                       implies_width, last);
  }
}

}  // namespace

void write_text_report(const Analysis& a, std::ostream& out) {
  write_graph(a, out);
  write_energy_and_conditions(a.context, out);
  write_implications(a, out);
  if (a.run) write_run(*a.run, a.context, out);
  write_summary(a, out);
}

}  // namespace jamsim::analysis
