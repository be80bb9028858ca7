#include "app/view/page_data.hpp"

#include <fmt/format.h>

#include <optional>

#include "app/trace/trace_record.hpp"

namespace jamsim {

void append_script_safe(std::string& out, std::string_view json) {
  std::size_t from = 0;
  for (std::size_t at = json.find('<'); at != std::string_view::npos; at = json.find('<', from)) {
    out.append(json.substr(from, at - from));
    out.append("\\u003c");
    from = at + 1;
  }
  out.append(json.substr(from));
}

std::string embedded_trace(const std::string& path, std::string& warnings) {
  TraceReader reader(path);
  std::string data;
  while (const auto r = reader.next()) {
    append_script_safe(data, r->text());
    data.push_back('\n');
  }
  // A truncated trace would show a run that is not the one recorded: no page is made of it.
  if (const std::optional<int> cut = reader.cut_off_line())
    throw TraceInputError(fmt::format(
        "{}: line {} is cut off: the trace is truncated (no page is written of it)", path, *cut));
  for (const std::string& w : reader.warnings()) warnings += w + "\n";
  return data;
}

}  // namespace jamsim
