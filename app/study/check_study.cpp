#include "app/study/check_study.hpp"

#include <optional>
#include <string>

#include "app/errors/input_error.hpp"
#include "app/scenario/yaml_reader.hpp"

namespace jamsim::study {
namespace {

bool within(const std::string& error_key, const std::string& key) {
  if (error_key.rfind(key, 0) != 0) return false;
  return error_key.size() == key.size() || error_key[key.size()] == '.' ||
         error_key[key.size()] == '[';
}

bool about_the_study(const InputError& e, const std::string& key) {
  return within(e.key(), key) &&
         (e.problem() == InputProblem::unknown_key || e.problem() == InputProblem::wrong_type);
}

// The loader's error about `key` when it is one the study file must own, else nothing.
std::optional<InputError> try_load(const ScenarioCheck& load, const std::vector<Override>& with,
                                   const std::string& key) {
  try {
    load(with);
  } catch (const InputError& e) {
    if (about_the_study(e, key)) return e;
  } catch (const Error&) {
    // Anything else is the run's to report.
  }
  return std::nullopt;
}

// Through the reader, whose fail() is compiled once: GCC 12 at -O3 warns falsely (-Wrestrict,
// its bug 105329) about InputError's message when it is built inline here.
[[noreturn]] void refuse(const Study& study, const Where& at, const std::string& key,
                         const std::string& message) {
  YAML::Mark mark = YAML::Mark::null_mark();
  if (at.line > 0) {
    mark.line = at.line - 1;
    mark.column = at.column - 1;
  }
  yaml::Reader(study.path).fail(mark, key, message);
}

class Checker {
 public:
  Checker(const Study& study, const ScenarioCheck& load) : study_(study), load_(load) {
    for (const Setting& s : study.set)
      base_.push_back(Override{s.key, s.value.canonical, s.value.where.origin});
  }

  // One load: the error names at most one key, the most specific `set` key it lies within.
  void set() const {
    if (study_.set.empty()) return;
    try {
      load_(base_);
    } catch (const InputError& e) {
      const Setting* owner = nullptr;
      for (const Setting& s : study_.set)
        if (about_the_study(e, s.key) && (owner == nullptr || s.key.size() > owner->key.size()))
          owner = &s;
      if (owner != nullptr) refuse(study_, owner->value.where, "set." + owner->key, e.message());
    } catch (const Error&) {
      // The run's to report.
    }
  }

  // `what` prefixes the loader's message (a distribution's "does not fit its key").
  void value(const std::string& key, const Value& v, const std::string& path,
             const std::string& what = "") const {
    std::vector<Override> with = base_;
    with.push_back(Override{key, v.canonical, v.where.origin});
    if (const auto e = try_load(load_, with, key))
      refuse(study_, v.where, path, what + e->message() + " (the value " + v.canonical + ")");
  }

  void axes(const std::vector<Axis>& axes, const std::string& section) const {
    for (const Axis& a : axes) {
      const std::string path = section + "." + a.key;
      if (a.is_range) {
        value(a.key, a.value(0), path);
        value(a.key, a.value(a.size() - 1), path);
        continue;
      }
      for (std::size_t i = 0; i < a.values.size(); ++i)
        value(a.key, a.values[i], path + "[" + std::to_string(i) + "]");
    }
  }

  void random(const RunPoint& first) const {
    const std::string what = "the distribution does not fit its key: ";
    for (std::size_t i = 0; i < study_.random.size(); ++i) {
      const RandomKey& k = study_.random[i];
      const std::string path = "random." + k.key;
      if (k.kind == Distribution::choice) {
        for (const Value& c : k.choices) value(k.key, c, path, what);
        continue;
      }
      value(k.key, Value{first.drawn[i].value, k.where}, path, what);
    }
  }

 private:
  const Study& study_;
  const ScenarioCheck& load_;
  std::vector<Override> base_;
};

}  // namespace

void check_study(const Study& study, const ScenarioCheck& load, const ListLengths& list_lengths) {
  const Checker check(study, load);
  check.set();
  check.axes(study.grid, "grid");
  check.axes(study.zip, "zip");
  if (!study.random.empty()) check.random(RunPlan(study, list_lengths).run(0));
}

}  // namespace jamsim::study
