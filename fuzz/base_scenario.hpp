// The scenario the override and study targets apply their inputs to: the shipped paper Case 1
// (scenarios/paper-case-1.yaml), read once, so the targets follow the shipped file.
#pragma once

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

namespace jamsim::fuzzing {

inline const std::string& base_scenario() {
  static const std::string text = [] {
    std::ifstream in(JAMSIM_SOURCE_DIR "/scenarios/paper-case-1.yaml", std::ios::binary);
    std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (!in && !in.eof()) std::abort();  // a fuzz run without its base would test nothing
    return bytes;
  }();
  return text;
}

}  // namespace jamsim::fuzzing
