// `jamsim view`: the trace checked by the typed reader, then one page with the data inline,
// written under a temporary name and renamed only once it is whole (app/run/staged_file.hpp).
#include "app/view/view_command.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/errors/exit_status.hpp"
#include "app/run/staged_file.hpp"
#include "app/trace/recorder.hpp"
#include "app/trace/trace_record.hpp"
#include "app/view/page_data.hpp"
#include "app/view/viewer_page.hpp"

namespace jamsim {
namespace {

// A scenario file is at most 1 MiB (docs/scenario.md); a bigger one is not a scenario.
constexpr std::size_t kMaxScenarioBytes = std::size_t{1} << 20;

std::string read_scenario(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TraceInputError(fmt::format("{}: cannot read the scenario", path));
  std::string text;
  char buf[65536];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxScenarioBytes)
      throw TraceInputError(fmt::format("{}: not a scenario (more than 1 MiB)", path));
  }
  if (in.bad()) throw TraceInputError(fmt::format("{}: cannot read the scenario", path));
  return text;
}

// The scenario must be the file the trace was run from: the header's `scenario_sha1`.
void check_scenario(const std::string& path, const std::string& text, const std::string& trace) {
  TraceReader reader(trace);
  const auto header = reader.next();
  const std::string want = header ? header->string_or("scenario_sha1", "") : "";
  const std::string got = sha1_hex(text);
  if (got != want)
    throw TraceInputError(fmt::format(
        "{}: not the scenario {} was run from (its sha1 is {}, the trace's scenario_sha1 is {})",
        path, trace, got, want.empty() ? "missing" : want));
}

std::string page_text(std::string_view page, const std::string& data, const std::string& scenario) {
  const std::size_t at = page.find(kViewerDataMarker);
  std::string html;
  html.reserve(page.size() + data.size() + scenario.size() + 256);
  html.append(page.substr(0, at));
  html.append("<script type=\"application/x-ndjson\" id=\"jamsim-trace\">");
  html.append(data);
  html.append("</script>\n<script type=\"application/json\" id=\"jamsim-scenario\">");
  append_script_safe(html, nlohmann::json(scenario).dump(-1, ' ', false,
                                                         nlohmann::json::error_handler_t::replace));
  html.append("</script>\n");
  html.append(page.substr(at + kViewerDataMarker.size()));
  return html;
}

bool write_page(const std::string& path, const std::string& html) {
  StagedFile staged(path, true);
  std::ofstream file(staged.open_path(), std::ios::binary | std::ios::trunc);
  file.write(html.data(), static_cast<std::streamsize>(html.size()));
  file.close();
  if (!file) {
    staged.discard();
    return false;
  }
  return staged.keep();
}

}  // namespace

std::string default_page_path(const std::string& trace) {
  for (const std::string suffix : {".trace.jsonl", ".jsonl"})
    if (trace.size() > suffix.size() && trace.ends_with(suffix))
      return trace.substr(0, trace.size() - suffix.size()) + ".html";
  return trace + ".html";
}

int view_command(const ViewCommand& cmd, std::ostream& out, std::ostream& err) {
  const std::string_view page = viewer_page();
  if (page.empty() || page.find(kViewerDataMarker) == std::string_view::npos) {
    err << "jamsim view: this jamsim was built without the viewer (Node.js or viewer/node_modules "
           "was missing at build time, or JAMSIM_VIEWER=OFF): run scripts/setup.sh, then build "
           "again\n";
    return kExitInternal;
  }
  const std::string path = cmd.out.empty() ? default_page_path(cmd.trace) : cmd.out;
  std::error_code same_error;
  if (std::filesystem::equivalent(path, cmd.trace, same_error)) {
    err << fmt::format("jamsim view: {}: the page would overwrite the trace: give another --out\n",
                       path);
    return kExitBadInput;
  }
  std::string html;
  try {
    std::string warnings;
    const std::string data = embedded_trace(cmd.trace, warnings);
    std::string scenario;
    if (!cmd.scenario.empty()) {
      scenario = read_scenario(cmd.scenario);
      check_scenario(cmd.scenario, scenario, cmd.trace);
    }
    err << warnings;
    html = page_text(page, data, scenario);
  } catch (const TraceInputError& e) {
    err << e.what() << "\n";
    return exit_status(e);
  }
  if (!write_page(path, html)) {
    err << fmt::format("jamsim view: {}: cannot write the page\n", path);
    return kExitInternal;
  }
  out << fmt::format("wrote {} ({:.1f} MB): open it in a browser\n", path,
                     static_cast<double>(html.size()) / 1e6);
  return kExitOk;
}

}  // namespace jamsim
