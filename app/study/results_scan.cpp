#include "app/study/results_scan.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "app/run/staged_file.hpp"
#include "app/study/input_error_at.hpp"

namespace jamsim::study {

namespace {

// Reads lines of at most kMaxRowBytes, telling whether each ended with its newline.
class LineReader {
 public:
  LineReader(std::istream& in, std::string path) : in_(in), path_(std::move(path)) {}
  // False at the end of the file with nothing read.
  bool next(std::string& line, bool& complete, std::int64_t line_number) {
    line.clear();
    complete = false;
    std::streambuf& buf = *in_.rdbuf();
    for (int c = buf.sbumpc(); c != std::char_traits<char>::eof(); c = buf.sbumpc()) {
      ++offset_;
      if (c == '\n') {
        complete = true;
        return true;
      }
      if (line.size() >= kMaxRowBytes)
        throw_input_error(path_, static_cast<int>(line_number), 0, "",
                          "a row is longer than " + std::to_string(kMaxRowBytes) + " bytes");
      line += static_cast<char>(c);
    }
    return !line.empty();
  }
  std::int64_t offset() const { return offset_; }

 private:
  std::istream& in_;
  std::string path_;
  std::int64_t offset_ = 0;
};

std::ifstream open_results(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, 0, 0, "", std::string("cannot open: ") + std::strerror(errno));
  return in;
}

// Reads a row again at its offset, seeking only when rows are not read in file order (a finished
// study's rows are nearly in id order, so this mostly reads straight through).
class RowReader {
 public:
  explicit RowReader(std::string path) : path_(std::move(path)), in_(open_results(path_)) {}
  std::string line_at(const RowLocation& at) {
    if (at.offset != next_) {
      in_.clear();
      in_.seekg(at.offset);
    }
    LineReader reader(in_, path_);
    std::string line;
    bool complete = false;
    if (!reader.next(line, complete, at.line) || !complete)
      throw std::runtime_error(path_ + " changed while it was read");
    next_ = at.offset + reader.offset();
    return line;
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ifstream in_;
  std::int64_t next_ = 0;
};

// What identifies a run: its replication and its axis values (a unit separator between them,
// which canonical JSON never holds).
std::string point_key(const RunPoint& p) {
  std::string key = std::to_string(p.replication);
  for (const KeyValue& kv : p.axes) key += '\x1f' + kv.value;
  return key;
}

std::string row_key(const std::vector<std::string>& fields, const RowColumns& c) {
  std::string key = fields[c.replication];
  for (std::size_t i = c.axes; i < c.random; ++i) key += '\x1f' + fields[i];
  return key;
}

void check_header(const std::string& path, const std::string& line, const ResultsLayout& layout) {
  const std::vector<std::string> want = header_fields(layout);
  const auto got = parse_csv_line(line);
  if (got && *got == want) return;
  std::string detail = "the header is not valid CSV";
  if (got) {
    std::size_t i = 0;
    while (i < got->size() && i < want.size() && (*got)[i] == want[i]) ++i;
    const std::string found = i < got->size() ? "`" + (*got)[i] + "`" : "nothing";
    const std::string expected = i < want.size() ? "`" + want[i] + "`" : "nothing";
    detail =
        "column " + std::to_string(i + 1) + " is " + found + " where this study has " + expected;
  }
  throw_input_error(path, 1, 1, "",
                    "the header is not this study's (" + detail +
                        "): the metrics, axes, random keys or --timings differ");
}

class Scanner {
 public:
  Scanner(const ResultsLayout& layout, TornLine torn)
      : layout_(layout), columns_(row_columns(layout)), torn_(torn) {}

  void read_file(const std::string& path) {
    auto& scan = out_.files.emplace_back();
    scan.path = path;
    std::ifstream in = open_results(path);
    LineReader reader(in, path);
    std::string line;
    bool complete = false;
    if (!reader.next(line, complete, 1)) return;  // an empty file: no header yet
    if (!complete) return torn_line(scan, 1);
    check_header(path, line, layout_);
    scan.header = true;
    scan.complete_bytes = reader.offset();
    for (std::int64_t number = 2; reader.next(line, complete, number); ++number) {
      if (!complete) return torn_line(scan, number);
      const std::vector<std::string> fields = parse_row(path, number, line);
      const RowLocation at{static_cast<std::int32_t>(out_.files.size() - 1), scan.complete_bytes,
                           number};
      rows_.emplace(hash_(row_key(fields, columns_)), at);
      scan.complete_bytes = reader.offset();
      ++scan.rows;
    }
  }

  ResultsScan match(const RunSource& source) {
    out_.by_id.assign(static_cast<std::size_t>(source.count), RowLocation{});
    std::int64_t matched = 0;
    for (std::int64_t id = 0; id < source.count; ++id) {
      const RunPoint point = source.at(id);
      const RowLocation found = find(point);
      out_.by_id[static_cast<std::size_t>(id)] = found;
      if (found.file >= 0) ++matched;
    }
    std::int64_t rows = 0;
    for (const auto& f : out_.files) rows += f.rows;
    out_.unmatched = rows - matched;
    if (out_.unmatched > 0)
      out_.notes.push_back(std::to_string(out_.unmatched) +
                           " rows belong to no run of this study and are left out");
    return std::move(out_);
  }

 private:
  void torn_line(ResultsScan::FileScan& scan, std::int64_t number) {
    const std::string where = scan.path + ":" + std::to_string(number);
    if (torn_ == TornLine::refuse)
      throw_input_error(scan.path, static_cast<int>(number), 1, "",
                        "the file ends in a torn row (no newline): its study was killed; "
                        "--resume it first");
    scan.torn = true;
    out_.notes.push_back(where + ": a torn last line (no newline) is dropped; its run is redone");
  }

  std::vector<std::string> parse_row(const std::string& path, std::int64_t number,
                                     const std::string& line) const {
    auto fields = parse_csv_line(line);
    const int n = static_cast<int>(number);
    if (!fields) throw_input_error(path, n, 1, "", "the row is not valid CSV");
    if (fields->size() != columns_.count)
      throw_input_error(path, n, 1, "",
                        "the row has " + std::to_string(fields->size()) +
                            " fields where the header has " + std::to_string(columns_.count));
    if (!parse_status((*fields)[columns_.status]))
      throw_input_error(path, n, static_cast<int>(columns_.status) + 1, "status",
                        "`" + (*fields)[columns_.status] + "` is not ok, invalid or failed");
    return std::move(*fields);
  }

  std::vector<std::string> reread(const RowLocation& at) {
    const std::string& path = out_.files[static_cast<std::size_t>(at.file)].path;
    RowReader& reader = readers_.try_emplace(at.file, path).first->second;
    return parse_row(path, at.line, reader.line_at(at));
  }

  RowLocation find(const RunPoint& point) {
    const std::string key = point_key(point);
    const auto [begin, end] = rows_.equal_range(hash_(key));
    RowLocation found;
    for (auto it = begin; it != end; ++it) {
      const std::vector<std::string> fields = reread(it->second);
      if (row_key(fields, columns_) != key) continue;
      if (found.file >= 0) duplicate(point, found, it->second);
      found = it->second;
      check_identity(point, found, fields);
    }
    return found;
  }

  // Names the later row (in file order, then line order) as the duplicate of the earlier.
  [[noreturn]] void duplicate(const RunPoint& point, RowLocation a, RowLocation b) const {
    if (std::pair(b.file, b.line) < std::pair(a.file, a.line)) std::swap(a, b);
    const auto& fa = out_.files[static_cast<std::size_t>(a.file)];
    const auto& fb = out_.files[static_cast<std::size_t>(b.file)];
    throw_input_error(fb.path, static_cast<int>(b.line), 1, "",
                      "a second row of run " + std::to_string(point.id) + " (replication " +
                          std::to_string(point.replication) + " of its point); the first is " +
                          fa.path + ":" + std::to_string(a.line) +
                          " (a study that lists a value twice in an axis has that point twice: "
                          "remove the repeat)");
  }

  void check_identity(const RunPoint& point, const RowLocation& at,
                      const std::vector<std::string>& fields) {
    const std::string& path = out_.files[static_cast<std::size_t>(at.file)].path;
    const int line = static_cast<int>(at.line);
    const std::string run = "the row of run " + std::to_string(point.id) + " has ";
    const std::string why = ": the study's seed or random changed, so its rows cannot be reused";
    if (fields[columns_.seed] != std::to_string(point.seed))
      throw_input_error(path, line, static_cast<int>(columns_.seed) + 1, "seed",
                        run + "seed " + fields[columns_.seed] + " where the study gives " +
                            std::to_string(point.seed) + why);
    for (std::size_t k = 0; k < point.drawn.size(); ++k)
      if (fields[columns_.random + k] != point.drawn[k].value)
        throw_input_error(path, line, static_cast<int>(columns_.random + k) + 1, point.drawn[k].key,
                          run + fields[columns_.random + k] + " where the study draws " +
                              point.drawn[k].value + why);
  }

  const ResultsLayout& layout_;
  RowColumns columns_;
  TornLine torn_;
  ResultsScan out_;
  std::hash<std::string> hash_;
  std::unordered_multimap<std::size_t, RowLocation> rows_;
  std::unordered_map<std::int32_t, RowReader> readers_;
};

}  // namespace

ResultsScan scan_results(const std::vector<std::string>& files, const ResultsLayout& layout,
                         const RunSource& source, TornLine torn) {
  Scanner scanner(layout, torn);
  for (const std::string& f : files) scanner.read_file(f);
  return scanner.match(source);
}

namespace {

std::string rewrite_row(RowReader& in, const RowLocation& at, std::int64_t id,
                        const RowColumns& columns, RowCounts& counts) {
  auto fields = parse_csv_line(in.line_at(at));
  if (!fields) throw std::runtime_error(in.path() + " changed while it was read");
  (*fields)[0] = std::to_string(id);
  switch (parse_status((*fields)[columns.status]).value_or(RunStatus::failed)) {
    case RunStatus::ok:
      ++counts.ok;
      break;
    case RunStatus::invalid:
      ++counts.invalid;
      break;
    case RunStatus::failed:
      ++counts.failed;
      break;
  }
  std::string out;
  for (std::size_t i = 0; i < fields->size(); ++i) {
    if (i > 0) out += ',';
    out += csv_field((*fields)[i]);
  }
  return out + '\n';
}

RowCounts write_rows(std::ofstream& out, const ResultsScan& scan, const RowColumns& columns,
                     const std::function<bool(std::int64_t)>& keep) {
  RowCounts counts;
  std::vector<RowReader> inputs;
  inputs.reserve(scan.files.size());
  for (const auto& f : scan.files) inputs.emplace_back(f.path);
  for (std::size_t id = 0; id < scan.by_id.size(); ++id) {
    const RowLocation& at = scan.by_id[id];
    const auto run = static_cast<std::int64_t>(id);
    if (at.file < 0 || !keep(run)) continue;
    const auto file = static_cast<std::size_t>(at.file);
    out << rewrite_row(inputs[file], at, run, columns, counts);
  }
  return counts;
}

}  // namespace

RowCounts write_sorted(const ResultsScan& scan, const ResultsLayout& layout,
                       const std::string& path, const std::function<bool(std::int64_t)>& keep) {
  StagedFile staged(path, true);
  RowCounts counts;
  try {
    std::ofstream out(staged.open_path(), std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + staged.open_path());
    out << header_line(layout);
    counts = write_rows(out, scan, row_columns(layout), keep);
    out.close();
    if (!out) throw std::runtime_error("cannot write " + staged.open_path());
  } catch (...) {
    staged.discard();
    throw;
  }
  if (!staged.keep()) throw std::runtime_error("cannot rename the sorted results to " + path);
  return counts;
}

}  // namespace jamsim::study
