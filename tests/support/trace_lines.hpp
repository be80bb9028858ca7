// The old name of support/run.hpp, kept while tests/app/analyze/test_analysis.cpp (edited in
// another branch) still includes it; it goes when that file includes support/run.hpp.
#pragma once

#include "support/run.hpp"
