// Temporary. The test support namespace was jamsim::testing, which inside namespace jamsim hid
// gtest's ::testing; it is jamsim::test now. This alias keeps building the test files that other
// branches are editing and that still say testing:: (tests/app/analyze/test_analysis.cpp). It
// goes, with its include in the support headers, once those branches land and say test::.
#pragma once

namespace jamsim {
namespace test {}
namespace testing = test;
}  // namespace jamsim
