// A study without a scenario, for the results code's tests: a grid of axes (last fastest) times
// replications, a seed from the point and the replication only (as the real plan's), two drawn
// values from the seed (one a JSON list, whose commas the CSV must quote), and a deterministic
// fake run whose metrics come from the point.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "app/study/manifest.hpp"
#include "app/study/results_layout.hpp"
#include "app/study/run_source.hpp"

namespace jamsim::test {

struct FakeStudy {
  std::vector<std::pair<std::string, std::vector<std::string>>> axes;
  std::int64_t replications = 1;

  std::int64_t count() const {
    std::int64_t n = replications;
    for (const auto& a : axes) n *= static_cast<std::int64_t>(a.second.size());
    return n;
  }

  study::RunPoint at(std::int64_t id) const {
    study::RunPoint p;
    p.id = id;
    p.replication = id % replications;
    std::int64_t rest = id / replications;
    p.axes.resize(axes.size());
    for (std::size_t i = axes.size(); i-- > 0;) {
      const auto n = static_cast<std::int64_t>(axes[i].second.size());
      p.axes[i] = {axes[i].first, axes[i].second[static_cast<std::size_t>(rest % n)]};
      rest /= n;
    }
    std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the point's values and replication
    const auto mix = [&](const std::string& s) {
      for (const char c : s) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
      h = (h ^ 0x1f) * 1099511628211ull;
    };
    for (const auto& kv : p.axes) mix(kv.value);
    mix(std::to_string(p.replication));
    p.seed = h;
    std::string x0(1, '[');
    x0 += std::to_string(h % 5);
    x0 += ',';
    x0 += std::to_string(h / 7 % 5);
    x0 += ']';
    p.drawn = {{"attacker.offset", std::to_string(h % 3)}, {"network.x0", x0}};
    return p;
  }

  study::RunSource source() const {
    return {count(), [this](std::int64_t id) { return at(id); }};
  }

  study::ResultsLayout layout() const {
    study::ResultsLayout l;
    for (const auto& a : axes) l.axes.push_back(a.first);
    l.random = {"attacker.offset", "network.x0"};
    l.metrics = {"clusters", "wasted_D", "verdict"};
    return l;
  }

  study::StudyIdentity identity() const {
    study::StudyIdentity s;
    s.name = "fake";
    s.study_sha1 = "study-";  // appended: "..." + std::string&& trips gcc 12's -Wrestrict
    s.study_sha1 += std::to_string(count());
    s.scenario_sha1 = "0123456789abcdef";
    s.set = {{"steps", "300"}};
    s.version = "test";
    s.replications = replications;
    for (const auto& a : axes) s.axes.push_back({a.first, a.second});
    s.random = {"attacker.offset", "network.x0"};
    return s;
  }
};

// A result that depends on the point only, as a real run's does.
inline study::RunResult fake_result(const study::RunPoint& p) {
  study::RunResult r;
  if (p.seed % 11 == 0) {
    r.status = study::RunStatus::invalid;
    r.error = "attacker: period 3 > horizon 2,\nsee docs/scenario.md";
    return r;
  }
  r.metrics = {std::to_string(p.seed % 4 + 1), std::to_string(static_cast<double>(p.seed % 97) / 8),
               p.seed % 2 == 0 ? "consistent" : "not settled"};
  return r;
}

}  // namespace jamsim::test

#include <fstream>
#include <sstream>

#include "app/study/study_runner.hpp"

namespace jamsim::test {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void spit(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

// The study run whole (or the selected part), as `jamsim sweep` would.
inline study::StudyOutcome run_fake(const FakeStudy& s, const std::string& out,
                                    study::StudyRunOptions options = {},
                                    study::RunFunction run = fake_result) {
  options.out = out;
  if (options.execute.jobs == 0) options.execute.jobs = 2;
  return study::run_study(options, s.layout(), s.identity(), s.source(), run);
}

}  // namespace jamsim::test
