#include "app/study/selection.hpp"

#include <algorithm>
#include <charconv>

#include "app/study/input_error_at.hpp"

namespace jamsim::study {

namespace {

std::optional<std::int64_t> parse_id(std::string_view text) {
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || v < 0) return std::nullopt;
  return v;
}

std::pair<std::int64_t, std::int64_t> parse_item(std::string_view item, std::int64_t count) {
  const auto bad = [&](const std::string& why) {
    std::string message(1, '`');
    message += item;
    throw_input_error("--runs", 0, 0, "", message + "`: " + why);
  };
  const std::size_t dash = item.find('-');
  const auto from = parse_id(item.substr(0, dash));
  const auto to = dash == std::string_view::npos ? from : parse_id(item.substr(dash + 1));
  if (!from || !to) bad("not a run id or a range FROM-TO of run ids");
  if (*to < *from) bad("the range ends before it starts");
  if (*to >= count)
    bad("run " + std::to_string(*to) + " is not in the study, which has " + std::to_string(count) +
        " runs (0.." + std::to_string(count - 1) + ")");
  return {*from, *to};
}

}  // namespace

Selection Selection::runs(std::string_view text, std::int64_t count) {
  Selection s;
  std::vector<std::pair<std::int64_t, std::int64_t>> items;
  while (true) {
    const std::size_t comma = text.find(',');
    items.push_back(parse_item(text.substr(0, comma), count));
    if (comma == std::string_view::npos) break;
    text.remove_prefix(comma + 1);
  }
  std::sort(items.begin(), items.end());
  for (const auto& r : items) {
    if (!s.ranges_.empty() && r.first <= s.ranges_.back().second + 1)
      s.ranges_.back().second = std::max(s.ranges_.back().second, r.second);
    else
      s.ranges_.push_back(r);
  }
  return s;
}

Selection Selection::shard(std::string_view text) {
  const std::size_t slash = text.find('/');
  const auto index = parse_id(text.substr(0, slash));
  const auto count =
      slash == std::string_view::npos ? std::nullopt : parse_id(text.substr(slash + 1));
  if (!index || !count || *count < 1 || *index < 1 || *index > *count) {
    std::string message(1, '`');  // appended: "..." + std::string&& trips gcc 12's -Wrestrict
    message += text;
    message += "` is not I/N with 1 <= I <= N (the I-th of N shards)";
    throw_input_error("--shard", 0, 0, "", message);
  }
  Selection s;
  s.shard_ = *index - 1;
  s.shards_ = *count;
  return s;
}

Selection Selection::operator&(const Selection& other) const {
  Selection s = *this;
  if (other.shards_ != 1) {
    s.shard_ = other.shard_;
    s.shards_ = other.shards_;
  }
  if (!other.ranges_.empty()) {
    if (ranges_.empty()) {
      s.ranges_ = other.ranges_;
    } else {
      s.ranges_.clear();
      for (const auto& a : ranges_)
        for (const auto& b : other.ranges_)
          if (std::max(a.first, b.first) <= std::min(a.second, b.second))
            s.ranges_.emplace_back(std::max(a.first, b.first), std::min(a.second, b.second));
    }
  }
  return s;
}

bool Selection::contains(std::int64_t id) const {
  if (id % shards_ != shard_) return false;
  if (ranges_.empty()) return true;
  const auto it = std::upper_bound(ranges_.begin(), ranges_.end(), std::pair{id, INT64_MAX});
  return it != ranges_.begin() && std::prev(it)->second >= id;
}

std::optional<std::int64_t> Selection::next(std::int64_t from, std::int64_t count) const {
  // The first id >= from in the stride, then the first range that holds one.
  const auto stride = [&](std::int64_t x) {
    return x + ((shard_ - x % shards_) + shards_) % shards_;
  };
  std::int64_t id = stride(std::max<std::int64_t>(from, 0));
  if (!ranges_.empty()) {
    auto it = std::lower_bound(ranges_.begin(), ranges_.end(), id,
                               [](const auto& r, std::int64_t x) { return r.second < x; });
    for (; it != ranges_.end(); ++it) {
      const std::int64_t first = stride(std::max(id, it->first));
      if (first <= it->second) {
        id = first;
        break;
      }
    }
    if (it == ranges_.end()) return std::nullopt;
  }
  if (id >= count) return std::nullopt;
  return id;
}

std::int64_t Selection::size(std::int64_t count) const {
  std::int64_t n = 0;
  for (auto id = next(0, count); id; id = next(*id + 1, count)) ++n;
  return n;
}

std::string Selection::describe() const {
  if (all()) return "all";
  std::string out;
  if (!ranges_.empty()) {
    out = "runs ";
    for (std::size_t i = 0; i < ranges_.size(); ++i) {
      if (i > 0) out += ',';
      out += std::to_string(ranges_[i].first);
      if (ranges_[i].second != ranges_[i].first) out += '-' + std::to_string(ranges_[i].second);
    }
  }
  if (shards_ != 1) {
    if (!out.empty()) out += ", ";
    out += "shard " + std::to_string(shard_ + 1) + "/" + std::to_string(shards_);
  }
  return out;
}

}  // namespace jamsim::study
