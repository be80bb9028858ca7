#include "app/study/results_layout.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace jamsim::study {

std::string_view status_name(RunStatus status) {
  switch (status) {
    case RunStatus::ok:
      return "ok";
    case RunStatus::invalid:
      return "invalid";
    case RunStatus::failed:
      return "failed";
  }
  return "failed";
}

std::optional<RunStatus> parse_status(std::string_view text) {
  for (const RunStatus s : {RunStatus::ok, RunStatus::invalid, RunStatus::failed})
    if (text == status_name(s)) return s;
  return std::nullopt;
}

std::vector<std::string> header_fields(const ResultsLayout& layout) {
  std::vector<std::string> out{"run", "replication", "seed"};
  out.insert(out.end(), layout.axes.begin(), layout.axes.end());
  out.insert(out.end(), layout.random.begin(), layout.random.end());
  out.emplace_back("status");
  out.emplace_back("error");
  out.insert(out.end(), layout.metrics.begin(), layout.metrics.end());
  if (layout.timings) out.emplace_back("wall_seconds");
  return out;
}

namespace {

void append_fields(std::string& line, const std::vector<std::string>& fields) {
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    line += csv_field(fields[i]);
  }
}

void check_keys(const std::vector<std::string>& keys, const std::vector<KeyValue>& values,
                const char* what) {
  bool same = keys.size() == values.size();
  for (std::size_t i = 0; same && i < keys.size(); ++i) same = keys[i] == values[i].key;
  if (!same)
    throw std::logic_error(std::string("format_row: the point's ") + what +
                           " do not match the results layout");
}

// A character that a field must be quoted for (besides the comma), or that a line cannot hold.
bool is_special(char c) {
  return c == '"' || c == '\r' || c == '\n';
}

std::string wall_text(double seconds) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", seconds);
  return buf;
}

}  // namespace

std::string header_line(const ResultsLayout& layout) {
  std::string line;
  append_fields(line, header_fields(layout));
  return line + '\n';
}

std::string format_row(const ResultsLayout& layout, const RunPoint& point,
                       const RunResult& result) {
  check_keys(layout.axes, point.axes, "axes");
  check_keys(layout.random, point.drawn, "random keys");
  if (result.metrics.size() > layout.metrics.size())
    throw std::logic_error("format_row: more metric values than metric columns");
  std::vector<std::string> fields{std::to_string(point.id), std::to_string(point.replication),
                                  std::to_string(point.seed)};
  fields.reserve(row_columns(layout).count);
  for (const KeyValue& kv : point.axes) fields.push_back(kv.value);
  for (const KeyValue& kv : point.drawn) fields.push_back(kv.value);
  fields.emplace_back(status_name(result.status));
  fields.push_back(result.error);
  fields.insert(fields.end(), result.metrics.begin(), result.metrics.end());
  fields.resize(fields.size() + layout.metrics.size() - result.metrics.size());
  if (layout.timings) fields.push_back(result.wall_seconds ? wall_text(*result.wall_seconds) : "");
  std::string line;
  append_fields(line, fields);
  return line + '\n';
}

std::string csv_field(std::string_view text) {
  if (!std::any_of(text.begin(), text.end(), [](char c) { return c == ',' || is_special(c); }))
    return std::string(text);
  std::string flat;
  flat.reserve(text.size());
  bool quote = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\r' || c == '\n') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      flat += ' ';
      continue;
    }
    if (c == ',' || c == '"') quote = true;
    flat += c;
  }
  if (!quote) return flat;
  std::string out = "\"";
  for (const char c : flat) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::optional<std::vector<std::string>> parse_csv_line(std::string_view line) {
  std::vector<std::string> fields(1);
  std::size_t i = 0;
  while (i <= line.size()) {
    std::string& field = fields.back();
    if (i < line.size() && line[i] == '"') {
      for (++i;; ++i) {
        if (i >= line.size()) return std::nullopt;  // an unterminated quote
        if (line[i] != '"') {
          field += line[i];
        } else if (i + 1 < line.size() && line[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          ++i;
          break;
        }
      }
      if (i < line.size() && line[i] != ',') return std::nullopt;  // text after a closing quote
    } else {
      const std::size_t end = std::min(line.find(',', i), line.size());
      const std::string_view text = line.substr(i, end - i);
      if (std::any_of(text.begin(), text.end(), is_special)) return std::nullopt;
      field.assign(text);
      i = end;
    }
    if (i >= line.size()) break;
    ++i;  // the comma
    fields.emplace_back();
  }
  return fields;
}

RowColumns row_columns(const ResultsLayout& layout) {
  RowColumns c;
  c.random = c.axes + layout.axes.size();
  c.status = c.random + layout.random.size();
  c.error = c.status + 1;
  c.metrics = c.error + 1;
  c.count = c.metrics + layout.metrics.size() + (layout.timings ? 1 : 0);
  return c;
}

}  // namespace jamsim::study
