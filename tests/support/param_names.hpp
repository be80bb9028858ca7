// gtest names of value-parameterised tests taken from their string parameter: gtest allows only
// letters, digits and '_', and a scenario's name has '-'.
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace jamsim::test {

struct ParamName {
  std::string operator()(const ::testing::TestParamInfo<std::string>& info) const {
    std::string name = info.param;
    for (char& c : name)
      if (c == '-') c = '_';
    return name;
  }
};

}  // namespace jamsim::test
